// OWL 2 Functional-Style Syntax (what SOMA and ROBOT write as .ofn) into triples, by the OWL 2 mapping to
// RDF graphs; OWL/XML is read into the same structural form (rdf_xml_reader.cpp recognises it).
#pragma once

#include <string>

#include "ezskiros/ontology/rdf_graph.hpp"

namespace ezs::ontology {

/// Reads `path`. Throws InputError (file:line) on a syntax error, an undeclared prefix, or a construct
/// OWL 2 does not define.
RdfGraph read_owl_functional(const std::string& path);

/// Same, from text in memory; `name` is used in messages and, when `base_iri` is empty, for the base IRI.
RdfGraph read_owl_functional_text(const std::string& text, const std::string& name, const std::string& base_iri = "");

}  // namespace ezs::ontology
