#include "ezskiros/ontology/xml_lines.hpp"

#include <libxml/SAX2.h>

#include <cstdint>
#include <limits>

namespace ezs::ontology {

namespace {

/// libxml2's line of a node saturates here (xmlNode::line is an unsigned short).
constexpr long kSaturated = std::numeric_limits<unsigned short>::max();

/// libxml2's own start-of-element handler, then the line it could not keep, in the node's application field
/// (_private, which libxml2 itself never sets or frees). The line is the one libxml2 gives a node below 65,535:
/// the input's line when the start tag has been read.
void start_element(void* ctx, const xmlChar* localname, const xmlChar* prefix, const xmlChar* uri, int namespace_count,
                   const xmlChar** namespaces, int attribute_count, int defaulted_count, const xmlChar** attributes) {
  xmlSAX2StartElementNs(ctx, localname, prefix, uri, namespace_count, namespaces, attribute_count, defaulted_count,
                        attributes);
  const auto* ctxt = static_cast<xmlParserCtxtPtr>(ctx);
  if (ctxt->node != nullptr && ctxt->input != nullptr && ctxt->input->line >= kSaturated)
    ctxt->node->_private = reinterpret_cast<void*>(static_cast<std::intptr_t>(ctxt->input->line));
}

/// A parser context whose element handler notes lines (start_element); its handler table is its own.
xmlParserCtxtPtr line_noting_context() {
  xmlParserCtxtPtr ctxt = xmlNewParserCtxt();
  if (ctxt != nullptr && ctxt->sax != nullptr) ctxt->sax->startElementNs = start_element;
  return ctxt;
}

}  // namespace

xmlDocPtr read_xml_memory(const std::string& text, const std::string& name, int options) {
  if (text.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) return nullptr;
  xmlParserCtxtPtr ctxt = line_noting_context();
  if (ctxt == nullptr) return nullptr;
  xmlDocPtr doc = xmlCtxtReadMemory(ctxt, text.data(), static_cast<int>(text.size()), name.c_str(), nullptr, options);
  xmlFreeParserCtxt(ctxt);
  return doc;
}

xmlDocPtr read_xml_file(const std::string& path, int options) {
  xmlParserCtxtPtr ctxt = line_noting_context();
  if (ctxt == nullptr) return nullptr;
  xmlDocPtr doc = xmlCtxtReadFile(ctxt, path.c_str(), nullptr, options);
  xmlFreeParserCtxt(ctxt);
  return doc;
}

int xml_line(const xmlNode* n) {
  const long line = xmlGetLineNo(n);
  if (line >= kSaturated && n->type == XML_ELEMENT_NODE && n->_private != nullptr)
    return static_cast<int>(reinterpret_cast<std::intptr_t>(n->_private));
  return static_cast<int>(line);
}

}  // namespace ezs::ontology
