// A DOM walk over the RDF/XML grammar (W3C RDF 1.1 XML Syntax): node elements, property elements,
// rdf:parseType Resource/Collection/Literal, rdf:about/ID/nodeID/resource/datatype, xml:base, xml:lang and
// property attributes. What OWL files use; reification (rdf:ID on property elements) is ignored.
#include "ezskiros/ontology/rdf_xml_reader.hpp"

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xmlerror.h>

#include <algorithm>
#include <cstring>

#include <libxml/entities.h>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/ontology/input_file.hpp"
#include "ezskiros/ontology/limits.hpp"

namespace ezs::ontology {

namespace {

const std::string kRdf = vocab::rdf;
const std::string kXml = vocab::xml;

// libxml2 reports through a global callback: collect the first error of the parse in progress.
struct ErrorCollector {
  std::string message;
  int line = 0;
};

extern "C" void collect_xml_error(void* ctx, xmlErrorPtr error) {
  auto* collector = static_cast<ErrorCollector*>(ctx);
  if (error == nullptr || error->level < XML_ERR_ERROR || !collector->message.empty()) return;
  std::string msg = error->message != nullptr ? error->message : "malformed XML";
  while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
  collector->message = msg;
  collector->line = error->line;
}

// External entities and DTDs are never loaded: a file on a robot must not reach the network or other files.
extern "C" xmlParserInputPtr refuse_external_entity(const char*, const char*, xmlParserCtxtPtr) {
  return nullptr;  // libxml2 then reports "failed to load external entity", which fails the parse
}

std::string str(const xmlChar* s) {
  return s == nullptr ? std::string() : reinterpret_cast<const char*>(s);
}

std::string ns_of(const xmlNode* n) {
  return n->ns != nullptr ? str(n->ns->href) : std::string();
}
std::string ns_of(const xmlAttr* a) {
  return a->ns != nullptr ? str(a->ns->href) : std::string();
}

class Walker {
 public:
  Walker(RdfGraph& g, std::string name) : graph_(g), name_(std::move(name)) {}

  void document(xmlNode* root, const std::string& base) {
    const std::string b = base_of(root, base);
    if (ns_of(root) == kRdf && str(root->name) == "RDF") {
      for (xmlNode* c = root->children; c != nullptr; c = c->next)
        if (c->type == XML_ELEMENT_NODE) node_element(c, b, lang_of(root, ""));
    } else {
      node_element(root, b, "");
    }
  }

 private:
  RdfGraph& graph_;
  std::string name_;
  int blank_counter_ = 0;

  [[noreturn]] void fail(const xmlNode* n, const std::string& msg) const {
    throw InputError({name_, static_cast<int>(xmlGetLineNo(n))}, msg);
  }

  Term fresh_blank() { return {Term::Kind::blank, "_:" + name_ + "#g" + std::to_string(++blank_counter_), {}, {}}; }
  Term named_blank(const std::string& id) const { return {Term::Kind::blank, "_:" + name_ + "#" + id, {}, {}}; }
  static Term iri(std::string v) { return {Term::Kind::iri, std::move(v), {}, {}}; }

  void emit(const Term& s, const std::string& p, const Term& o, const xmlNode* at) {
    graph_.triples.push_back({s, iri(p), o, static_cast<int>(xmlGetLineNo(at))});
  }

  static const xmlAttr* attr(const xmlNode* n, const std::string& ns, const char* local) {
    for (const xmlAttr* a = n->properties; a != nullptr; a = a->next)
      if (ns_of(a) == ns && std::strcmp(reinterpret_cast<const char*>(a->name), local) == 0) return a;
    return nullptr;
  }
  static std::string value(const xmlAttr* a) {
    if (a == nullptr) return {};
    xmlChar* v = xmlNodeListGetString(a->doc, a->children, 1);
    std::string s = str(v);
    xmlFree(v);
    return s;
  }
  static std::string base_of(const xmlNode* n, const std::string& inherited) {
    const xmlAttr* a = attr(n, kXml, "base");
    return a != nullptr ? resolve_iri(inherited, value(a)) : inherited;
  }
  static std::string lang_of(const xmlNode* n, const std::string& inherited) {
    const xmlAttr* a = attr(n, kXml, "lang");
    return a != nullptr ? value(a) : inherited;
  }
  static std::string element_iri(const xmlNode* n) { return ns_of(n) + str(n->name); }

  static bool is_syntax_attr(const xmlAttr* a) {
    const std::string ns = ns_of(a);
    if (ns == kXml) return true;
    if (ns.empty()) return true;  // unqualified attributes are not RDF (RDF/XML forbids them)
    if (ns != kRdf) return false;
    const std::string local = str(a->name);
    return local == "about" || local == "ID" || local == "nodeID" || local == "resource" || local == "datatype" ||
           local == "parseType" || local == "type";
  }

  Term subject_of(const xmlNode* n, const std::string& base) {
    if (const xmlAttr* a = attr(n, kRdf, "about")) return iri(resolve_iri(base, value(a)));
    if (const xmlAttr* a = attr(n, kRdf, "ID")) return iri(resolve_iri(base, "#" + value(a)));
    if (const xmlAttr* a = attr(n, kRdf, "nodeID")) return named_blank(value(a));
    return fresh_blank();
  }

  Term node_element(xmlNode* n, const std::string& inherited_base, const std::string& inherited_lang) {
    if (n->ns == nullptr) fail(n, "element <" + str(n->name) + "> has no namespace: not RDF/XML");
    const std::string base = base_of(n, inherited_base);
    const std::string lang = lang_of(n, inherited_lang);
    Term s = subject_of(n, base);
    if (!(ns_of(n) == kRdf && str(n->name) == "Description")) emit(s, kRdf + "type", iri(element_iri(n)), n);
    if (const xmlAttr* t = attr(n, kRdf, "type")) emit(s, kRdf + "type", iri(resolve_iri(base, value(t))), n);
    for (const xmlAttr* a = n->properties; a != nullptr; a = a->next) {
      if (is_syntax_attr(a)) continue;
      emit(s, ns_of(a) + str(a->name), {Term::Kind::literal, value(a), {}, lang}, n);
    }
    int li = 0;
    for (xmlNode* c = n->children; c != nullptr; c = c->next) {
      if (c->type == XML_ELEMENT_NODE) property_element(s, c, base, lang, li);
    }
    return s;
  }

  void property_element(const Term& s, xmlNode* p, const std::string& inherited_base, const std::string& inherited_lang,
                        int& li) {
    if (p->ns == nullptr) fail(p, "property element <" + str(p->name) + "> has no namespace: not RDF/XML");
    const std::string base = base_of(p, inherited_base);
    const std::string lang = lang_of(p, inherited_lang);
    std::string pred = element_iri(p);
    if (pred == kRdf + "li") pred = kRdf + "_" + std::to_string(++li);

    if (const xmlAttr* r = attr(p, kRdf, "resource")) {
      emit(s, pred, iri(resolve_iri(base, value(r))), p);
      return;
    }
    if (const xmlAttr* r = attr(p, kRdf, "nodeID")) {
      emit(s, pred, named_blank(value(r)), p);
      return;
    }
    const std::string parse_type = value(attr(p, kRdf, "parseType"));
    if (parse_type == "Resource") {
      Term o = fresh_blank();
      emit(s, pred, o, p);
      int inner_li = 0;
      for (xmlNode* c = p->children; c != nullptr; c = c->next)
        if (c->type == XML_ELEMENT_NODE) property_element(o, c, base, lang, inner_li);
      return;
    }
    if (parse_type == "Collection") {
      collection(s, pred, p, base, lang);
      return;
    }
    if (parse_type == "Literal") {
      std::string xml;
      for (xmlNode* c = p->children; c != nullptr; c = c->next) {
        xmlBufferPtr buf = xmlBufferCreate();
        xmlNodeDump(buf, p->doc, c, 0, 0);
        xml += str(xmlBufferContent(buf));
        xmlBufferFree(buf);
      }
      emit(s, pred, {Term::Kind::literal, xml, kRdf + "XMLLiteral", {}}, p);
      return;
    }
    xmlNode* child_element = nullptr;
    for (xmlNode* c = p->children; c != nullptr; c = c->next) {
      if (c->type != XML_ELEMENT_NODE) continue;
      if (child_element != nullptr) fail(c, "property element <" + str(p->name) + "> holds more than one node");
      child_element = c;
    }
    if (child_element != nullptr) {
      emit(s, pred, node_element(child_element, base, lang), p);
      return;
    }
    // Property attributes on an empty property element describe a fresh blank node.
    bool has_property_attrs = false;
    for (const xmlAttr* a = p->properties; a != nullptr; a = a->next) has_property_attrs |= !is_syntax_attr(a);
    if (has_property_attrs) {
      Term o = fresh_blank();
      emit(s, pred, o, p);
      for (const xmlAttr* a = p->properties; a != nullptr; a = a->next)
        if (!is_syntax_attr(a)) emit(o, ns_of(a) + str(a->name), {Term::Kind::literal, value(a), {}, lang}, p);
      return;
    }
    xmlChar* text = xmlNodeGetContent(p);
    const std::string datatype = value(attr(p, kRdf, "datatype"));
    emit(s, pred,
         {Term::Kind::literal, str(text), datatype.empty() ? std::string() : resolve_iri(base, datatype),
          datatype.empty() ? lang : std::string()},
         p);
    xmlFree(text);
  }

  void collection(const Term& s, const std::string& pred, xmlNode* p, const std::string& base,
                  const std::string& lang) {
    Term head = iri(kRdf + "nil");
    Term previous;
    bool first = true;
    for (xmlNode* c = p->children; c != nullptr; c = c->next) {
      if (c->type != XML_ELEMENT_NODE) continue;
      Term cell = fresh_blank();
      if (first) {
        head = cell;
        first = false;
      } else {
        emit(previous, kRdf + "rest", cell, c);
      }
      emit(cell, kRdf + "first", node_element(c, base, lang), c);
      previous = cell;
    }
    if (!first) emit(previous, kRdf + "rest", iri(kRdf + "nil"), p);
    emit(s, pred, head, p);
  }
};

/// A declared external entity is an error even though the loader already refused to fetch it: the document
/// would silently lose the entity's text otherwise.
void refuse_external_entities(xmlDocPtr doc, const std::string& text, const std::string& name) {
  for (xmlDtdPtr dtd : {doc->intSubset, doc->extSubset}) {
    if (dtd == nullptr) continue;
    if (dtd->SystemID != nullptr || dtd->ExternalID != nullptr)
      throw InputError({name, 1}, "external DTD '" + str(dtd->SystemID) + "' refused (ezskiros loads no external DTD)");
    for (xmlNodePtr n = dtd->children; n != nullptr; n = n->next) {
      if (n->type != XML_ENTITY_DECL) continue;
      auto* e = reinterpret_cast<xmlEntityPtr>(n);
      if (e->etype == XML_INTERNAL_GENERAL_ENTITY || e->etype == XML_INTERNAL_PREDEFINED_ENTITY) continue;
      const std::string entity = str(e->name);
      const auto at = text.find("<!ENTITY " + entity);
      const int line = at == std::string::npos
                           ? 1
                           : 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
      throw InputError({name, line}, "external entity '" + entity + "' refused (ezskiros loads no external entities)");
    }
  }
}

std::string default_base(const std::string& name) {
  std::error_code ec;
  const auto abs = std::filesystem::absolute(name, ec);
  return "file://" + (ec ? name : abs.string());
}

RdfGraph parse(const std::string& text, const std::string& name) {
  xmlInitParser();
  ErrorCollector errors;
  xmlSetStructuredErrorFunc(&errors, collect_xml_error);
  const xmlExternalEntityLoader previous_loader = xmlGetExternalEntityLoader();
  xmlSetExternalEntityLoader(refuse_external_entity);
  // NOENT expands the internal DTD entities; NONET refuses the network. No DTDLOAD: no external DTD.
  const int options = XML_PARSE_NOENT | XML_PARSE_NONET | XML_PARSE_NOWARNING;
  xmlDocPtr doc = nullptr;
  if (text.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    errors.message = "file too large";
  } else {
    doc = xmlReadMemory(text.data(), static_cast<int>(text.size()), name.c_str(), nullptr, options);
  }
  xmlSetExternalEntityLoader(previous_loader);
  xmlSetStructuredErrorFunc(nullptr, nullptr);

  if (doc == nullptr || !errors.message.empty()) {
    if (doc != nullptr) xmlFreeDoc(doc);
    throw InputError({name, errors.line},
                     "not well-formed XML: " + (errors.message.empty() ? "empty document" : errors.message));
  }
  RdfGraph graph{name, {}};
  try {
    refuse_external_entities(doc, text, name);
    xmlNode* root = xmlDocGetRootElement(doc);
    if (root == nullptr) throw InputError({name, 0}, "not RDF/XML: no root element");
    Walker(graph, name).document(root, default_base(name));
  } catch (...) {
    xmlFreeDoc(doc);
    throw;
  }
  xmlFreeDoc(doc);
  return graph;
}

}  // namespace

RdfGraph read_rdf_xml(const std::string& path) {
  return parse(read_input_file(path, limits::input_bytes), path);
}

RdfGraph read_rdf_xml_text(const std::string& text, const std::string& name) {
  return parse(text, name);
}

}  // namespace ezs::ontology
