// A DOM walk over the RDF/XML grammar (W3C RDF 1.1 XML Syntax, section 7): node elements, property
// elements of every form, rdf:parseType Resource/Collection/Literal (exclusive-canonical XML literals),
// rdf:about/ID/nodeID/resource/datatype, reification by rdf:ID on property elements, xml:base, xml:lang and
// property attributes; the grammar's errors (syntax names out of place, conflicting attributes, rdf:ID
// given twice, IDs that are not XML names) are refused with their line. A document whose root is OWL/XML's
// <Ontology> goes to owl_xml_reader.cpp instead.
#include "ezskiros/ontology/rdf_xml_reader.hpp"

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xmlerror.h>

#include <libxml/entities.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/ontology/input_file.hpp"
#include "ezskiros/ontology/limits.hpp"
#include "ezskiros/ontology/utf8.hpp"
#include "ezskiros/ontology/xml_lines.hpp"
#include "owl_xml_reader.hpp"

namespace ezs::ontology {

namespace {

const std::string kRdf = vocab::rdf;
const std::string kXml = vocab::xml;

// libxml2 reports through a global callback: collect the first error of the parse in progress.
std::string str(const xmlChar* s) {
  return s == nullptr ? std::string() : reinterpret_cast<const char*>(s);
}

std::string ns_of(const xmlNode* n) {
  return n->ns != nullptr ? str(n->ns->href) : std::string();
}
std::string ns_of(const xmlAttr* a) {
  return a->ns != nullptr ? str(a->ns->href) : std::string();
}

bool is_space(const std::string& s) {
  return s.find_first_not_of(" \t\r\n") == std::string::npos;
}

/// XML 1.0 (5th edition) NameStartChar without ':' (an NCName's first character).
bool is_name_start(char32_t c) {
  return (c >= 'A' && c <= 'Z') || c == '_' || (c >= 'a' && c <= 'z') || (c >= 0xC0 && c <= 0xD6) ||
         (c >= 0xD8 && c <= 0xF6) || (c >= 0xF8 && c <= 0x2FF) || (c >= 0x370 && c <= 0x37D) ||
         (c >= 0x37F && c <= 0x1FFF) || (c >= 0x200C && c <= 0x200D) || (c >= 0x2070 && c <= 0x218F) ||
         (c >= 0x2C00 && c <= 0x2FEF) || (c >= 0x3001 && c <= 0xD7FF) || (c >= 0xF900 && c <= 0xFDCF) ||
         (c >= 0xFDF0 && c <= 0xFFFD) || (c >= 0x10000 && c <= 0xEFFFF);
}
bool is_name_char(char32_t c) {
  return is_name_start(c) || c == '-' || c == '.' || (c >= '0' && c <= '9') || c == 0xB7 ||
         (c >= 0x300 && c <= 0x36F) || (c >= 0x203F && c <= 0x2040);
}

/// An XML NCName: what rdf:ID and rdf:nodeID values must be.
bool is_ncname(const std::string& s) {
  std::size_t i = 0;
  char32_t c = 0;
  for (bool first = true; i < s.size(); first = false)
    if (!next_code_point(s, i, c) || !(first ? is_name_start(c) : is_name_char(c))) return false;
  return !s.empty();
}

// The rdf: names that are syntax, never a node element, property element or property attribute
// (RDF 1.1 XML Syntax, section 7.2.2-7.2.5: coreSyntaxTerms and oldTerms).
bool is_core_or_old(const std::string& local) {
  for (const char* n :
       {"RDF", "ID", "about", "parseType", "resource", "nodeID", "datatype", "aboutEach", "aboutEachPrefix", "bagID"})
    if (local == n) return true;
  return false;
}

/// Exclusive XML canonicalization (the XMLLiteral lexical form RDF 1.1 asks for) of an element's content:
/// namespaces declared where first visibly used, attributes sorted, empty elements written open/close,
/// comments dropped, characters escaped as c14n does.
const xmlAttr* attr_named(const xmlNode* n, const std::string& ns, const char* local) {
  for (const xmlAttr* a = n->properties; a != nullptr; a = a->next)
    if (ns_of(a) == ns && std::strcmp(reinterpret_cast<const char*>(a->name), local) == 0) return a;
  return nullptr;
}

class ExclusiveC14n {
 public:
  std::string content(const xmlNode* parent) {
    std::string out;
    for (const xmlNode* c = parent->children; c != nullptr; c = c->next) node(c, {}, out);
    return out;
  }

 private:
  using Scope = std::map<std::string, std::string>;  // prefix -> namespace rendered by an output ancestor

  /// c14n's escaping: text escapes & < > and CR; attribute values & < " and TAB, LF, CR.
  static std::string escape(const std::string& s, bool attribute) {
    std::string out;
    for (char c : s) {
      if (c == '&')
        out += "&amp;";
      else if (c == '<')
        out += "&lt;";
      else if (c == '>' && !attribute)
        out += "&gt;";
      else if (c == '"' && attribute)
        out += "&quot;";
      else if (c == '\t' && attribute)
        out += "&#x9;";
      else if (c == '\n' && attribute)
        out += "&#xA;";
      else if (c == '\r')
        out += "&#xD;";
      else
        out += c;
    }
    return out;
  }
  static std::string prefix_of(const xmlNs* ns) {
    return ns != nullptr && ns->prefix != nullptr ? str(ns->prefix) : "";
  }
  static std::string qname(const xmlNs* ns, const xmlChar* name) {
    const std::string p = prefix_of(ns);
    return p.empty() ? str(name) : p + ":" + str(name);
  }

  void node(const xmlNode* n, const Scope& scope, std::string& out) {
    if (n->type == XML_TEXT_NODE || n->type == XML_CDATA_SECTION_NODE) {
      out += escape(str(n->content), false);
    } else if (n->type == XML_PI_NODE) {
      out += "<?" + str(n->name) + (n->content != nullptr && *n->content != 0 ? " " + str(n->content) : "") + "?>";
    } else if (n->type == XML_ELEMENT_NODE) {
      element(n, scope, out);
    }
  }

  void element(const xmlNode* n, const Scope& inherited, std::string& out) {
    Scope scope = inherited;
    std::map<std::string, std::string> declare;  // prefix -> namespace, sorted by prefix (default first)
    auto use = [&](const xmlNs* ns) {
      const std::string prefix = prefix_of(ns), uri = ns != nullptr ? str(ns->href) : "";
      if (prefix == "xml") return;
      const auto it = scope.find(prefix);
      if (it == scope.end() ? !uri.empty() : it->second != uri) {
        declare[prefix] = uri;
        scope[prefix] = uri;
      }
    };
    use(n->ns);
    std::vector<std::pair<std::pair<std::string, std::string>, std::string>> attrs;  // (ns, local) -> rendered
    for (const xmlAttr* a = n->properties; a != nullptr; a = a->next) {
      if (a->ns != nullptr) use(a->ns);
      xmlChar* v = xmlNodeListGetString(a->doc, a->children, 1);
      attrs.push_back({{a->ns != nullptr ? str(a->ns->href) : "", str(a->name)},
                       qname(a->ns, a->name) + "=\"" + escape(str(v), true) + "\""});
      xmlFree(v);
    }
    std::sort(attrs.begin(), attrs.end());
    out += "<" + qname(n->ns, n->name);
    for (const auto& [prefix, uri] : declare)
      out += std::string(" xmlns") + (prefix.empty() ? "" : ":" + prefix) + "=\"" + escape(uri, true) + "\"";
    for (const auto& a : attrs) out += " " + a.second;
    out += ">";
    for (const xmlNode* c = n->children; c != nullptr; c = c->next) node(c, scope, out);
    out += "</" + qname(n->ns, n->name) + ">";
  }
};

class Walker {
 public:
  Walker(RdfGraph& g, std::string name) : graph_(g), name_(std::move(name)) {}

  void document(xmlNode* root, const std::string& base) {
    const std::string b = base_of(root, base);
    if (ns_of(root) == kRdf && str(root->name) == "RDF") {
      for (const xmlAttr* a = root->properties; a != nullptr; a = a->next)
        if (kind_of(a) != Attr::ignored) fail(root, "rdf:RDF takes no attributes but xml:lang and xml:base");
      for (xmlNode* c = root->children; c != nullptr; c = c->next) {
        if (c->type == XML_ELEMENT_NODE)
          node_element(c, b, lang_of(root, ""));
        else if (is_text(c))
          fail(c, "text directly inside rdf:RDF: only node elements belong there");
      }
    } else {
      node_element(root, b, "");
    }
  }

 private:
  enum class Attr { ignored, about, id, node_id, resource, datatype, parse_type, property, forbidden };

  RdfGraph& graph_;
  std::string name_;
  int blank_counter_ = 0;
  std::set<std::string> ids_;  // rdf:ID IRIs given so far: each may be given once

  [[noreturn]] void fail(const xmlNode* n, const std::string& msg) const {
    throw InputError({name_, xml_line(n)}, "not valid RDF/XML: " + msg);
  }

  static bool is_text(const xmlNode* c) {
    return (c->type == XML_TEXT_NODE || c->type == XML_CDATA_SECTION_NODE) && !is_space(str(c->content));
  }

  Term fresh_blank() { return {Term::Kind::blank, "_:" + name_ + "#g" + std::to_string(++blank_counter_), {}, {}}; }
  Term named_blank(const xmlNode* at, const std::string& id) const {
    if (!is_ncname(id)) fail(at, "rdf:nodeID '" + id + "' is not an XML name (NCName)");
    return {Term::Kind::blank, "_:" + name_ + "#" + id, {}, {}};
  }
  static Term iri(std::string v) { return {Term::Kind::iri, std::move(v), {}, {}}; }

  Term id_iri(const xmlNode* at, const std::string& id, const std::string& base) {
    if (!is_ncname(id)) fail(at, "rdf:ID '" + id + "' is not an XML name (NCName)");
    std::string v = resolve_iri(base, "#" + id);
    if (!ids_.insert(v).second) fail(at, "rdf:ID '" + id + "' is given twice (both name <" + v + ">)");
    return iri(std::move(v));
  }

  void emit(const Term& s, const std::string& p, const Term& o, const xmlNode* at) {
    graph_.triples.push_back({s, iri(p), o, xml_line(at)});
  }

  /// The statement s p o, reified as `reify` when the property element has an rdf:ID.
  void emit_statement(const Term& s, const std::string& p, const Term& o, const xmlNode* at,
                      const std::optional<Term>& reify) {
    emit(s, p, o, at);
    if (!reify) return;
    emit(*reify, kRdf + "type", iri(kRdf + "Statement"), at);
    emit(*reify, kRdf + "subject", s, at);
    emit(*reify, kRdf + "predicate", iri(p), at);
    emit(*reify, kRdf + "object", o, at);
  }

  static std::string value(const xmlAttr* a) {
    if (a == nullptr) return {};
    xmlChar* v = xmlNodeListGetString(a->doc, a->children, 1);
    std::string s = str(v);
    xmlFree(v);
    return s;
  }
  static std::string base_of(const xmlNode* n, const std::string& inherited) {
    const xmlAttr* a = attr_named(n, kXml, "base");
    return a != nullptr ? resolve_iri(inherited, value(a)) : inherited;
  }
  static std::string lang_of(const xmlNode* n, const std::string& inherited) {
    const xmlAttr* a = attr_named(n, kXml, "lang");
    return a != nullptr ? value(a) : inherited;
  }
  static std::string element_iri(const xmlNode* n) { return ns_of(n) + str(n->name); }

  /// What an attribute is (RDF 1.1 XML Syntax 6.1.4 and 7.2): xml: attributes and unqualified ones whose
  /// names begin with "xml" are ignored; unqualified attributes otherwise are not RDF/XML.
  Attr kind_of(const xmlAttr* a) const {
    const std::string ns = ns_of(a), local = str(a->name);
    if (ns == kXml) return Attr::ignored;
    if (ns.empty()) {
      std::string lower = local.substr(0, 3);
      std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
      if (lower == "xml") return Attr::ignored;
      return Attr::forbidden;
    }
    if (ns != kRdf) return Attr::property;
    if (local == "about") return Attr::about;
    if (local == "ID") return Attr::id;
    if (local == "nodeID") return Attr::node_id;
    if (local == "resource") return Attr::resource;
    if (local == "datatype") return Attr::datatype;
    if (local == "parseType") return Attr::parse_type;
    if (local == "li" || local == "Description" || is_core_or_old(local)) return Attr::forbidden;
    return Attr::property;
  }
  [[noreturn]] void forbidden(const xmlNode* at, const xmlAttr* a) const {
    const std::string ns = ns_of(a);
    fail(at, (ns.empty() ? "attribute '" + str(a->name) + "' has no namespace"
                         : "rdf:" + str(a->name) + " is not allowed as an attribute") +
                 " on <" + str(at->name) + ">");
  }

  /// A property attribute's triple: rdf:type names a class (an IRI), every other one a literal.
  void property_attribute(const Term& s, const xmlAttr* a, const xmlNode* at, const std::string& base,
                          const std::string& lang) {
    const std::string p = ns_of(a) + str(a->name);
    if (p == kRdf + "type")
      emit(s, p, iri(resolve_iri(base, value(a))), at);
    else
      emit(s, p, {Term::Kind::literal, value(a), {}, lang}, at);
  }

  Term node_element(xmlNode* n, const std::string& inherited_base, const std::string& inherited_lang) {
    if (n->ns == nullptr) fail(n, "element <" + str(n->name) + "> has no namespace");
    const std::string local = str(n->name);
    if (ns_of(n) == kRdf && (local == "li" || is_core_or_old(local)))
      fail(n, "rdf:" + local + " cannot be a node element");
    const std::string base = base_of(n, inherited_base);
    const std::string lang = lang_of(n, inherited_lang);
    std::optional<Term> s;
    int identifying = 0;
    for (const xmlAttr* a = n->properties; a != nullptr; a = a->next) {
      switch (kind_of(a)) {
        case Attr::about:
          s = iri(resolve_iri(base, value(a)));
          ++identifying;
          break;
        case Attr::id:
          s = id_iri(n, value(a), base);
          ++identifying;
          break;
        case Attr::node_id:
          s = named_blank(n, value(a));
          ++identifying;
          break;
        case Attr::resource:
        case Attr::datatype:
        case Attr::parse_type:
        case Attr::forbidden:
          forbidden(n, a);
        default:
          break;
      }
    }
    if (identifying > 1) fail(n, "<" + local + "> has more than one of rdf:about, rdf:ID and rdf:nodeID");
    if (!s) s = fresh_blank();
    if (!(ns_of(n) == kRdf && local == "Description")) emit(*s, kRdf + "type", iri(element_iri(n)), n);
    for (const xmlAttr* a = n->properties; a != nullptr; a = a->next)
      if (kind_of(a) == Attr::property) property_attribute(*s, a, n, base, lang);
    int li = 0;
    for (xmlNode* c = n->children; c != nullptr; c = c->next) {
      if (c->type == XML_ELEMENT_NODE)
        property_element(*s, c, base, lang, li);
      else if (is_text(c))
        fail(c, "text inside node element <" + local + ">: a property element was expected");
    }
    return *s;
  }

  void property_element(const Term& s, xmlNode* p, const std::string& inherited_base, const std::string& inherited_lang,
                        int& li) {
    if (p->ns == nullptr) fail(p, "property element <" + str(p->name) + "> has no namespace");
    const std::string local = str(p->name);
    if (ns_of(p) == kRdf && (local == "Description" || is_core_or_old(local)))
      fail(p, "rdf:" + local + " cannot be a property element");
    const std::string base = base_of(p, inherited_base);
    const std::string lang = lang_of(p, inherited_lang);
    std::string pred = element_iri(p);
    if (pred == kRdf + "li") pred = kRdf + "_" + std::to_string(++li);

    const xmlAttr *id = nullptr, *node_id = nullptr, *resource = nullptr, *datatype = nullptr, *parse_type = nullptr;
    std::vector<const xmlAttr*> properties;
    for (const xmlAttr* a = p->properties; a != nullptr; a = a->next) {
      switch (kind_of(a)) {
        case Attr::id:
          id = a;
          break;
        case Attr::node_id:
          node_id = a;
          break;
        case Attr::resource:
          resource = a;
          break;
        case Attr::datatype:
          datatype = a;
          break;
        case Attr::parse_type:
          parse_type = a;
          break;
        case Attr::property:
          properties.push_back(a);
          break;
        case Attr::about:
        case Attr::forbidden:
          forbidden(p, a);
        case Attr::ignored:
          break;
      }
    }
    const std::optional<Term> reify = id != nullptr ? std::optional<Term>(id_iri(p, value(id), base)) : std::nullopt;
    xmlNode* child_element = nullptr;
    bool has_text = false;
    for (xmlNode* c = p->children; c != nullptr; c = c->next) {
      if (c->type == XML_ELEMENT_NODE) {
        if (child_element != nullptr && parse_type == nullptr)
          fail(c, "property element <" + local + "> holds more than one node element");
        child_element = c;
      } else if (c->type == XML_TEXT_NODE || c->type == XML_CDATA_SECTION_NODE) {
        has_text = has_text || !str(c->content).empty();
      }
    }

    if (parse_type != nullptr) {
      if (node_id != nullptr || resource != nullptr || datatype != nullptr || !properties.empty())
        fail(p, "rdf:parseType on <" + local +
                    "> cannot be combined with rdf:resource, rdf:nodeID, rdf:datatype "
                    "or property attributes");
      const std::string type = value(parse_type);
      if (type == "Resource") {
        Term o = fresh_blank();
        emit_statement(s, pred, o, p, reify);
        int inner_li = 0;
        for (xmlNode* c = p->children; c != nullptr; c = c->next) {
          if (c->type == XML_ELEMENT_NODE)
            property_element(o, c, base, lang, inner_li);
          else if (is_text(c))
            fail(c, "text inside rdf:parseType=\"Resource\": a property element was expected");
        }
      } else if (type == "Collection") {
        emit_statement(s, pred, collection(p, base, lang), p, reify);
      } else {  // "Literal", and every other value (RDF 1.1 XML Syntax 7.2.20)
        emit_statement(s, pred, {Term::Kind::literal, ExclusiveC14n().content(p), kRdf + "XMLLiteral", {}}, p, reify);
      }
      return;
    }
    if (child_element != nullptr) {
      for (xmlNode* c = p->children; c != nullptr; c = c->next)
        if (is_text(c)) fail(c, "property element <" + local + "> holds both text and a node element");
      if (node_id != nullptr || resource != nullptr || datatype != nullptr || !properties.empty())
        fail(p, "property element <" + local +
                    "> holds a node element and has rdf:resource, rdf:nodeID, "
                    "rdf:datatype or property attributes");
      emit_statement(s, pred, node_element(child_element, base, lang), p, reify);
      return;
    }
    if (has_text || (datatype != nullptr && resource == nullptr && node_id == nullptr && properties.empty())) {
      if (node_id != nullptr || resource != nullptr || !properties.empty())
        fail(p, "property element <" + local +
                    "> holds text and has rdf:resource, rdf:nodeID or property "
                    "attributes");
      xmlChar* text = xmlNodeGetContent(p);
      const std::string dt = datatype != nullptr ? resolve_iri(base, value(datatype)) : std::string();
      emit_statement(s, pred, {Term::Kind::literal, str(text), dt, dt.empty() ? lang : std::string()}, p, reify);
      xmlFree(text);
      return;
    }
    // An empty property element: an empty literal, or a resource that property attributes describe.
    if (datatype != nullptr)
      fail(p, "rdf:datatype on <" + local + "> with rdf:resource, rdf:nodeID or property attributes");
    if (resource != nullptr && node_id != nullptr)
      fail(p, "property element <" + local + "> has both rdf:resource and rdf:nodeID");
    if (resource == nullptr && node_id == nullptr && properties.empty()) {
      emit_statement(s, pred, {Term::Kind::literal, "", {}, lang}, p, reify);
      return;
    }
    const Term o = resource != nullptr  ? iri(resolve_iri(base, value(resource)))
                   : node_id != nullptr ? named_blank(p, value(node_id))
                                        : fresh_blank();
    emit_statement(s, pred, o, p, reify);
    for (const xmlAttr* a : properties) property_attribute(o, a, p, base, lang);
  }

  Term collection(xmlNode* p, const std::string& base, const std::string& lang) {
    Term head = iri(kRdf + "nil");
    Term previous;
    bool first = true;
    for (xmlNode* c = p->children; c != nullptr; c = c->next) {
      if (is_text(c)) fail(c, "text inside rdf:parseType=\"Collection\": node elements were expected");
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
    return head;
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

/// OWL/XML's root is owl:Ontology with OWL/XML's own attributes; as an RDF/XML node element it would have
/// rdf: attributes (rdf:about) and no unqualified ones.
bool is_owl_xml(const xmlNode* root) {
  if (ns_of(root) != vocab::owl || str(root->name) != "Ontology") return false;
  for (const xmlAttr* a = root->properties; a != nullptr; a = a->next)
    if (ns_of(a) == kRdf) return false;
  return true;
}

/// XML that is not RDF: say what it looks like rather than fail on its first element.
void refuse_other_xml(const xmlNode* root, const std::string& name) {
  const std::string local = str(root->name), ns = ns_of(root);
  const int line = xml_line(root);
  if (!ns.empty()) return;
  std::string what;
  if (local == "robot")
    what = " (a URDF robot description?)";
  else if (local == "sdf")
    what = " (an SDF world?)";
  else if (local == "launch")
    what = " (a ROS launch file?)";
  else if (local == "html")
    what = " (a web page?)";
  else if (local == "root" || local == "BehaviorTree")
    what = " (a task or behaviour tree?)";
  throw InputError({name, line}, "not RDF/XML: the root element <" + local + "> has no namespace" + what +
                                     "; an ontology's root is rdf:RDF");
}

RdfGraph parse(const std::string& text, const std::string& name, const std::string& base_iri) {
  xmlInitParser();
  // NOENT expands the internal DTD's entities (read_xml loads no external one).
  const XmlDocument doc = read_xml(text, name, XML_PARSE_NOENT);
  refuse_external_entities(doc.get(), text, name);
  xmlNode* root = xmlDocGetRootElement(doc.get());
  if (root == nullptr) throw InputError({name, 0}, "not RDF/XML: no root element");
  refuse_other_xml(root, name);
  const std::string base = base_iri.empty() ? file_base_iri(name) : base_iri;
  RdfGraph graph{name, {}};
  if (is_owl_xml(root))
    graph = read_owl_xml_document(root, name, base);
  else
    Walker(graph, name).document(root, base);
  return graph;
}

}  // namespace

RdfGraph read_rdf_xml(const std::string& path) {
  return parse(read_input_file(path, limits::input_bytes), path, "");
}

RdfGraph read_rdf_xml_text(const std::string& text, const std::string& name, const std::string& base_iri) {
  return parse(text, name, base_iri);
}

}  // namespace ezs::ontology
