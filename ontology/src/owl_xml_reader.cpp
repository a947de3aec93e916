#include "owl_xml_reader.hpp"

#include <cstring>
#include <map>

#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/ontology/limits.hpp"
#include "ezskiros/ontology/utf8.hpp"
#include "ezskiros/ontology/xml_lines.hpp"
#include "owl_structure.hpp"

namespace ezs::ontology {

namespace {

std::string str(const xmlChar* s) {
  return s == nullptr ? std::string() : reinterpret_cast<const char*>(s);
}

bool in_owl(const xmlNode* n) {
  return n->ns != nullptr && str(n->ns->href) == vocab::owl;
}

bool is_entity(const std::string& name) {
  for (const char* e : {"Class", "Datatype", "ObjectProperty", "DataProperty", "AnnotationProperty", "NamedIndividual"})
    if (name == e) return true;
  return false;
}

class Converter {
 public:
  Converter(std::string file) : file_(std::move(file)) {}

  OwlNode ontology(const xmlNode* root, const std::string& document_base) {
    const std::string base = base_of(root, document_base);
    OwlNode o = node("Ontology", root);
    if (const std::string v = attribute(root, "ontologyIRI"); !v.empty()) {
      o.args.push_back(iri_term(root, resolve_iri(base, v)));
      if (const std::string version = attribute(root, "versionIRI"); !version.empty())
        o.args.push_back(iri_term(root, resolve_iri(base, version)));
    }
    for (const xmlNode* c = root->children; c != nullptr; c = c->next) {
      if (c->type != XML_ELEMENT_NODE) continue;
      if (in_owl(c) && str(c->name) == "Prefix") {
        prefixes_[attribute(c, "name")] = resolve_iri(base, attribute(c, "IRI"));
        continue;
      }
      if (in_owl(c) && str(c->name) == "Import") {
        OwlNode i = node("Import", c);
        i.args.push_back(iri_term(c, resolve_iri(base_of(c, base), text(c))));
        o.args.push_back(std::move(i));
        continue;
      }
      o.args.push_back(element(c, base, false, 1));
    }
    return o;
  }

 private:
  std::string file_;
  std::map<std::string, std::string> prefixes_;  // Prefix name (no colon) -> IRI

  [[noreturn]] void fail(const xmlNode* n, const std::string& msg) const {
    throw InputError({file_, xml_line(n)}, "not valid OWL/XML: " + msg);
  }

  static OwlNode node(const std::string& construct, const xmlNode* at) {
    OwlNode n;
    n.construct = construct;
    n.line = xml_line(at);
    return n;
  }

  static std::string attribute(const xmlNode* n, const char* name, const char* ns = nullptr) {
    for (const xmlAttr* a = n->properties; a != nullptr; a = a->next) {
      const bool ns_ok = ns == nullptr ? a->ns == nullptr : a->ns != nullptr && str(a->ns->href) == ns;
      if (ns_ok && std::strcmp(reinterpret_cast<const char*>(a->name), name) == 0) {
        xmlChar* v = xmlNodeListGetString(a->doc, a->children, 1);
        std::string s = str(v);
        xmlFree(v);
        return s;
      }
    }
    return {};
  }
  static std::string base_of(const xmlNode* n, const std::string& inherited) {
    const std::string b = attribute(n, "base", vocab::xml);
    return b.empty() ? inherited : resolve_iri(inherited, b);
  }
  static std::string text(const xmlNode* n) {
    xmlChar* t = xmlNodeGetContent(n);
    std::string s = str(t);
    xmlFree(t);
    const auto first = s.find_first_not_of(" \t\r\n"), last = s.find_last_not_of(" \t\r\n");
    return first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
  }

  OwlNode iri_term(const xmlNode* at, std::string iri) const {
    if (iri.size() > limits::iri_bytes)
      fail(at, "an IRI of " + std::to_string(iri.size()) + " bytes; " + limits::limit_text(limits::iri_bytes));
    if (first_invalid_utf8(iri) != std::string::npos) fail(at, "an IRI that is not well-formed UTF-8");
    OwlNode n;
    n.line = xml_line(at);
    n.term = {Term::Kind::iri, std::move(iri), {}, {}};
    return n;
  }

  std::string abbreviated(const xmlNode* at, const std::string& name) const {
    const auto colon = name.find(':');
    const auto it = prefixes_.find(colon == std::string::npos ? std::string() : name.substr(0, colon));
    if (colon == std::string::npos || it == prefixes_.end())
      fail(at, "abbreviated IRI '" + name + "' names no declared <Prefix>");
    return it->second + name.substr(colon + 1);
  }

  /// An entity's IRI: IRI="..." (relative to xml:base) or abbreviatedIRI="prefix:local".
  OwlNode entity_term(const xmlNode* e, const std::string& base) const {
    if (const std::string v = attribute(e, "IRI"); !v.empty()) return iri_term(e, resolve_iri(base, v));
    if (const std::string v = attribute(e, "abbreviatedIRI"); !v.empty()) return iri_term(e, abbreviated(e, v));
    fail(e, "<" + str(e->name) + "> without IRI or abbreviatedIRI");
  }

  OwlNode literal(const xmlNode* e) const {
    std::string value;
    if (xmlChar* t = xmlNodeGetContent(e)) {
      value = str(t);
      xmlFree(t);
    }
    if (first_invalid_utf8(value) != std::string::npos || value.find('\0') != std::string::npos)
      fail(e, "a literal that is not well-formed UTF-8 or holds U+0000");
    std::string dt = attribute(e, "datatypeIRI");
    if (dt == std::string(vocab::rdf) + "PlainLiteral") dt.clear();
    OwlNode n;
    n.line = xml_line(e);
    n.term = {Term::Kind::literal, value, dt, dt.empty() ? attribute(e, "lang", vocab::xml) : std::string()};
    return n;
  }

  OwlNode element(const xmlNode* e, const std::string& inherited_base, bool declared, int depth) {
    if (depth > limits::owl_nesting)
      fail(e, "expressions nested more than " + std::to_string(limits::owl_nesting) +
                  " deep (docs/hardening.md, \"Limits\")");
    if (!in_owl(e)) fail(e, "element <" + str(e->name) + "> is not in the OWL namespace");
    const std::string base = base_of(e, inherited_base);
    const std::string name = str(e->name);
    if (is_entity(name)) {
      if (!declared) return entity_term(e, base);
      OwlNode n = node(name, e);
      n.args.push_back(entity_term(e, base));
      return n;
    }
    if (name == "IRI") return iri_term(e, resolve_iri(base, text(e)));
    if (name == "AbbreviatedIRI") return iri_term(e, abbreviated(e, text(e)));
    if (name == "Literal") return literal(e);
    if (name == "AnonymousIndividual") {
      OwlNode n;
      n.line = xml_line(e);
      n.term = {Term::Kind::blank, "_:" + file_ + "#" + attribute(e, "nodeID"), {}, {}};
      return n;
    }
    OwlNode n = node(name, e);
    if (const std::string card = attribute(e, "cardinality"); !card.empty()) {
      OwlNode count;
      count.line = n.line;
      count.term = {Term::Kind::literal, card, std::string(vocab::xsd) + "nonNegativeInteger", {}};
      n.args.push_back(std::move(count));
    }
    if (name == "FacetRestriction") n.args.push_back(iri_term(e, resolve_iri(base, attribute(e, "facet"))));
    for (const xmlNode* c = e->children; c != nullptr; c = c->next)
      if (c->type == XML_ELEMENT_NODE) n.args.push_back(element(c, base, name == "Declaration", depth + 1));
    return n;
  }
};

}  // namespace

RdfGraph read_owl_xml_document(const xmlNode* root, const std::string& name, const std::string& base) {
  RdfGraph graph{name, {}};
  map_owl_to_rdf(Converter(name).ontology(root, base), graph);
  return graph;
}

}  // namespace ezs::ontology
