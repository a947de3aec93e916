// XML documents read with every element's line, however long the file. libxml2 keeps a line in 16 bits of its
// node: past line 65,535 xmlGetLineNo says 65535, and XML_PARSE_BIG_LINES only borrows the line of the text
// beside the element (off by one or more, and none for an element among elements). Every XML reader of the
// project (task files, RDF/XML and OWL/XML, URDF) names lines in its errors and findings, so each reads through
// here. Include only where libxml2 is linked: the declarations take its types.
#pragma once

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <memory>
#include <string>

namespace ezs::ontology {

/// Frees a document read_xml returned.
struct XmlDocFree {
  void operator()(xmlDoc* d) const { xmlFreeDoc(d); }
};
using XmlDocument = std::unique_ptr<xmlDoc, XmlDocFree>;

/// `text`, named `name`, as every XML reader of the project reads it (docs/hardening.md): libxml2 with
/// XML_PARSE_NONET | XML_PARSE_NOWARNING and `options`, no external entity or DTD ever loaded (the entity
/// loader refuses them all while it parses), each element's line noted where libxml2 cannot keep it (xml_line).
/// Text that is not well-formed is an InputError with libxml2's first error and its line: "not well-formed XML:
/// ...". Never null.
XmlDocument read_xml(const std::string& text, const std::string& name, int options = 0);

/// The line of element `n` of a document read_xml parsed: xmlGetLineNo's where it is exact, the one noted at
/// parse time past line 65,534.
int xml_line(const xmlNode* n);

/// Whether `n` is an element whose local name is `name` (whatever its namespace): the URDF and SRDF readers walk
/// their elements by it.
inline bool xml_is_element(const xmlNode* n, const char* name) {
  return n->type == XML_ELEMENT_NODE && xmlStrcmp(n->name, reinterpret_cast<const xmlChar*>(name)) == 0;
}

/// The value of attribute `name` of element `n`, entities expanded, whatever its namespace (xmlGetProp); empty
/// when `n` has none. The task reader and the URDF reader read their attributes through it.
std::string xml_attribute(const xmlNode* n, const char* name);

}  // namespace ezs::ontology
