// OWL/XML (W3C OWL 2 XML Serialization) into triples: the document libxml2 parsed for the RDF/XML reader,
// whose root is owl:Ontology, read into the structural form owl_structure.hpp maps to RDF.
#pragma once

#include <libxml/tree.h>

#include <string>

#include "ezskiros/ontology/rdf_graph.hpp"

namespace ezs::ontology {

/// `root` is the <Ontology> element; `base` the document's base IRI. Throws InputError (name:line).
RdfGraph read_owl_xml_document(const xmlNode* root, const std::string& name, const std::string& base);

}  // namespace ezs::ontology
