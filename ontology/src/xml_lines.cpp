#include "ezskiros/ontology/xml_lines.hpp"

#include <libxml/SAX2.h>
#include <libxml/xmlerror.h>

#include "ezskiros/ontology/diagnostics.hpp"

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

/// libxml2's first error while read_xml parses, kept for its InputError.
struct ParseErrors {
  std::string message;
  int line = 0;
};
extern "C" void keep_first_error(void* ctx, xmlErrorPtr e) {
  auto* errors = static_cast<ParseErrors*>(ctx);
  if (e == nullptr || e->level < XML_ERR_ERROR || !errors->message.empty()) return;
  errors->message = e->message != nullptr ? e->message : "malformed XML";
  while (!errors->message.empty() && (errors->message.back() == '\n' || errors->message.back() == ' '))
    errors->message.pop_back();
  errors->line = e->line;
}

/// External entities and DTDs are never loaded: a file on a robot must not reach the network or other files.
/// libxml2 then reports "failed to load external entity", which fails the parse.
extern "C" xmlParserInputPtr refuse_external_entity(const char* /*url*/, const char* /*id*/,
                                                    xmlParserCtxtPtr /*ctxt*/) {
  return nullptr;
}

}  // namespace

XmlDocument read_xml(const std::string& text, const std::string& name, int options) {
  ParseErrors errors;
  xmlSetStructuredErrorFunc(&errors, keep_first_error);
  const xmlExternalEntityLoader previous_loader = xmlGetExternalEntityLoader();
  xmlSetExternalEntityLoader(refuse_external_entity);
  XmlDocument doc;
  if (text.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    errors.message = "file too large";
  } else if (xmlParserCtxtPtr ctxt = line_noting_context(); ctxt != nullptr) {
    doc.reset(xmlCtxtReadMemory(ctxt, text.data(), static_cast<int>(text.size()), name.c_str(), nullptr,
                                options | XML_PARSE_NONET | XML_PARSE_NOWARNING));
    xmlFreeParserCtxt(ctxt);
  }
  xmlSetExternalEntityLoader(previous_loader);
  xmlSetStructuredErrorFunc(nullptr, nullptr);
  if (!doc || !errors.message.empty())
    throw InputError({name, errors.line},
                     "not well-formed XML: " + (errors.message.empty() ? "empty document" : errors.message));
  return doc;
}

int xml_line(const xmlNode* n) {
  const long line = xmlGetLineNo(n);
  if (line >= kSaturated && n->type == XML_ELEMENT_NODE && n->_private != nullptr)
    return static_cast<int>(reinterpret_cast<std::intptr_t>(n->_private));
  return static_cast<int>(line);
}

std::string xml_attribute(const xmlNode* n, const char* name) {
  xmlChar* v = xmlGetProp(n, reinterpret_cast<const xmlChar*>(name));
  if (v == nullptr) return {};
  std::string out(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return out;
}

}  // namespace ezs::ontology
