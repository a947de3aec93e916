// One RDF file, in whichever supported syntax it is written, into the one triple model.
#pragma once

#include <string>

#include "ezskiros/ontology/rdf_format.hpp"
#include "ezskiros/ontology/rdf_graph.hpp"

namespace ezs::ontology {

/// Reads `path`, its syntax recognised by detect_rdf_format. Throws InputError (file:line).
RdfGraph read_rdf_file(const std::string& path);

/// Reads `text` as `format` (XML: RDF/XML or OWL/XML by its root element). `name` is used in messages and,
/// when `base_iri` is empty, as the base IRI (file_base_iri).
RdfGraph read_rdf_text(const std::string& text, const std::string& name, RdfFormat format,
                       const std::string& base_iri = "");

}  // namespace ezs::ontology
