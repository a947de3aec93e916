// XML documents read with every element's line, however long the file. libxml2 keeps a line in 16 bits of its
// node: past line 65,535 xmlGetLineNo says 65535, and XML_PARSE_BIG_LINES only borrows the line of the text
// beside the element (off by one or more, and none for an element among elements). Every XML reader of the
// project (task files, RDF/XML and OWL/XML, URDF) names lines in its errors and findings, so each reads through
// here. Include only where libxml2 is linked: the declarations take its types.
#pragma once

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <string>

namespace ezs::ontology {

/// Parses `text` as XML named `name` (libxml2's xmlReadMemory with `options`), noting each element's line where
/// libxml2 cannot (xml_line). Null where libxml2 returns no document; its errors go where xmlReadMemory's go.
xmlDocPtr read_xml_memory(const std::string& text, const std::string& name, int options);

/// The same for the file at `path` (xmlReadFile).
xmlDocPtr read_xml_file(const std::string& path, int options);

/// The line of element `n` of a document read_xml_memory or read_xml_file parsed: xmlGetLineNo's where it is
/// exact, the one noted at parse time past line 65,534.
int xml_line(const xmlNode* n);

}  // namespace ezs::ontology
