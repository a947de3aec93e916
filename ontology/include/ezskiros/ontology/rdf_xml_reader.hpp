// OWL RDF/XML into triples, with libxml2. Internal DTD entities (&sumo; in the IEEE-1872 files) are expanded;
// external entities and network access are refused.
#pragma once

#include <string>

#include "ezskiros/ontology/rdf_graph.hpp"

namespace ezs::ontology {

/// Reads `path`. Throws InputError (file:line) when it is not well-formed XML or not RDF/XML.
RdfGraph read_rdf_xml(const std::string& path);

/// Same, from text already in memory; `name` is used in messages and, when `base_iri` is empty, for the
/// base IRI (file_base_iri).
RdfGraph read_rdf_xml_text(const std::string& text, const std::string& name, const std::string& base_iri = "");

}  // namespace ezs::ontology
