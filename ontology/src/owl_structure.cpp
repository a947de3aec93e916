// The OWL 2 structural form into triples, following "OWL 2 Web Ontology Language Mapping to RDF Graphs",
// Table 1 (translation of axioms without annotations) and Tables 2-4 (expressions).
#include "owl_structure.hpp"

#include <map>

#include "ezskiros/ontology/diagnostics.hpp"

namespace ezs::ontology {

namespace {

const std::string kRdf = vocab::rdf;
const std::string kRdfs = vocab::rdfs;
const std::string kOwl = vocab::owl;
const std::string kXsd = vocab::xsd;

class Mapper {
 public:
  explicit Mapper(RdfGraph& g) : graph_(g) {}

  void ontology(const OwlNode& o) {
    std::size_t i = 0;
    Term self = fresh();
    if (i < o.args.size() && o.args[i].is_term()) self = o.args[i++].term;
    emit(self, kRdf + "type", iri(kOwl + "Ontology"), o);
    if (i < o.args.size() && o.args[i].is_term()) {
      emit(self, kOwl + "versionIRI", o.args[i].term, o.args[i]);
      ++i;
    }
    for (; i < o.args.size(); ++i) {
      const OwlNode& a = o.args[i];
      if (a.is_term()) fail(a, "a term where an axiom was expected in Ontology(...)");
      if (a.construct == "Import") {
        arity(a, 1);
        emit(self, kOwl + "imports", term(a.args[0]), a);
      } else if (a.construct == "Annotation") {
        annotation(self, a);
      } else {
        axiom(a);
      }
    }
  }

 private:
  RdfGraph& graph_;
  int blanks_ = 0;

  [[noreturn]] void fail(const OwlNode& n, const std::string& msg) const {
    throw InputError({graph_.file, n.line}, msg);
  }
  static Term iri(const std::string& v) { return {Term::Kind::iri, v, {}, {}}; }
  Term fresh() { return {Term::Kind::blank, "_:" + graph_.file + "#owl" + std::to_string(++blanks_), {}, {}}; }
  void emit(const Term& s, const std::string& p, const Term& o, const OwlNode& at) {
    graph_.triples.push_back({s, iri(p), o, at.line});
  }
  void emit(const Term& s, const Term& p, const Term& o, const OwlNode& at) {
    graph_.triples.push_back({s, p, o, at.line});
  }

  void arity(const OwlNode& n, std::size_t at_least, std::size_t at_most = 0) const {
    const std::size_t most = at_most == 0 ? at_least : at_most;
    if (n.args.size() < at_least || n.args.size() > most)
      fail(n, n.construct + " takes " +
                  (at_least == most ? std::to_string(at_least)
                                    : std::to_string(at_least) + " to " + std::to_string(most)) +
                  " arguments, not " + std::to_string(n.args.size()));
  }

  /// A term argument, or the node an expression maps to.
  Term term(const OwlNode& n) { return n.is_term() ? n.term : expression(n); }

  /// An RDF list of the arguments from `first` on.
  Term list(const OwlNode& n, std::size_t first) {
    Term head = iri(kRdf + "nil");
    Term previous;
    for (std::size_t i = first; i < n.args.size(); ++i) {
      const Term cell = fresh();
      if (i == first)
        head = cell;
      else
        emit(previous, kRdf + "rest", cell, n);
      emit(cell, kRdf + "first", term(n.args[i]), n.args[i]);
      previous = cell;
    }
    if (n.args.size() > first) emit(previous, kRdf + "rest", iri(kRdf + "nil"), n);
    return head;
  }

  Term typed(const std::string& type, const OwlNode& at) {
    Term x = fresh();
    emit(x, kRdf + "type", iri(type), at);
    return x;
  }

  Term restriction(const OwlNode& n, const OwlNode& property) {
    Term x = typed(kOwl + "Restriction", n);
    emit(x, kOwl + "onProperty", term(property), n);
    return x;
  }

  /// Class expressions, data ranges and property expressions (Tables 2-4).
  Term expression(const OwlNode& n) {
    const std::string& c = n.construct;
    static const std::map<std::string, std::pair<std::string, std::string>> kBoolean = {
        {"ObjectIntersectionOf", {"Class", "intersectionOf"}},
        {"ObjectUnionOf", {"Class", "unionOf"}},
        {"ObjectOneOf", {"Class", "oneOf"}},
        {"DataIntersectionOf", {"Datatype", "intersectionOf"}},
        {"DataUnionOf", {"Datatype", "unionOf"}},
        {"DataOneOf", {"Datatype", "oneOf"}}};
    if (const auto it = kBoolean.find(c); it != kBoolean.end()) {
      if (n.args.empty()) fail(n, c + " needs at least one argument");
      Term x = typed((it->second.first == "Class" ? kOwl : kRdfs) + it->second.first, n);
      emit(x, kOwl + it->second.second, list(n, 0), n);
      return x;
    }
    if (c == "ObjectComplementOf" || c == "DataComplementOf") {
      arity(n, 1);
      Term x = typed(c == "ObjectComplementOf" ? kOwl + "Class" : kRdfs + "Datatype", n);
      emit(x, kOwl + (c == "ObjectComplementOf" ? "complementOf" : "datatypeComplementOf"), term(n.args[0]), n);
      return x;
    }
    if (c == "ObjectInverseOf") {
      arity(n, 1);
      Term x = fresh();
      emit(x, kOwl + "inverseOf", term(n.args[0]), n);
      return x;
    }
    static const std::map<std::string, std::string> kValueRestriction = {{"ObjectSomeValuesFrom", "someValuesFrom"},
                                                                         {"ObjectAllValuesFrom", "allValuesFrom"},
                                                                         {"ObjectHasValue", "hasValue"},
                                                                         {"DataSomeValuesFrom", "someValuesFrom"},
                                                                         {"DataAllValuesFrom", "allValuesFrom"},
                                                                         {"DataHasValue", "hasValue"}};
    if (const auto it = kValueRestriction.find(c); it != kValueRestriction.end()) {
      arity(n, 2);  // (n-ary data restrictions over several properties are not supported)
      Term x = restriction(n, n.args[0]);
      emit(x, kOwl + it->second, term(n.args[1]), n);
      return x;
    }
    if (c == "ObjectHasSelf") {
      arity(n, 1);
      Term x = restriction(n, n.args[0]);
      emit(x, kOwl + "hasSelf", {Term::Kind::literal, "true", kXsd + "boolean", {}}, n);
      return x;
    }
    static const std::map<std::string, std::string> kCardinality = {
        {"ObjectMinCardinality", "min"}, {"ObjectMaxCardinality", "max"}, {"ObjectExactCardinality", ""},
        {"DataMinCardinality", "min"},   {"DataMaxCardinality", "max"},   {"DataExactCardinality", ""}};
    if (const auto it = kCardinality.find(c); it != kCardinality.end()) {
      arity(n, 2, 3);
      if (!n.args[0].is_term() || !n.args[0].term.is_literal()) fail(n, c + " starts with a number");
      Term x = restriction(n, n.args[1]);
      Term count = n.args[0].term;
      count.datatype = kXsd + "nonNegativeInteger";
      const std::string kind = it->second;
      if (n.args.size() == 2) {
        emit(x, kOwl + (kind.empty() ? "cardinality" : kind + "Cardinality"), count, n);
      } else {
        emit(x, kOwl + (kind.empty() ? "qualifiedCardinality" : kind + "QualifiedCardinality"), count, n);
        emit(x, kOwl + (c.rfind("Object", 0) == 0 ? "onClass" : "onDataRange"), term(n.args[2]), n);
      }
      return x;
    }
    if (c == "DatatypeRestriction") {
      if (n.args.size() < 2) fail(n, "DatatypeRestriction needs a datatype and at least one facet");
      Term x = typed(kRdfs + "Datatype", n);
      emit(x, kOwl + "onDatatype", term(n.args[0]), n);
      Term head = iri(kRdf + "nil"), previous;
      for (std::size_t i = 1; i < n.args.size(); ++i) {
        const OwlNode& f = n.args[i];
        if (f.is_term() || f.construct != "FacetRestriction" || f.args.size() != 2)
          fail(f, "DatatypeRestriction's facets are FacetRestriction(facet value)");
        const Term facet = fresh(), cell = fresh();
        emit(facet, term(f.args[0]), term(f.args[1]), f);
        if (i == 1)
          head = cell;
        else
          emit(previous, kRdf + "rest", cell, f);
        emit(cell, kRdf + "first", facet, f);
        previous = cell;
      }
      emit(previous, kRdf + "rest", iri(kRdf + "nil"), n);
      emit(x, kOwl + "withRestrictions", head, n);
      return x;
    }
    fail(n, "'" + c + "' is not an OWL 2 class, data range or property expression");
  }

  void annotation(const Term& subject, const OwlNode& a) {
    // Annotation([annotations] property value): annotations on annotations are not kept.
    if (a.args.size() < 2) fail(a, "Annotation takes a property and a value");
    emit(subject, term(a.args[a.args.size() - 2]), term(a.args.back()), a);
  }

  /// The axiom's arguments without its leading axiom annotations.
  static std::vector<const OwlNode*> operands(const OwlNode& n) {
    std::vector<const OwlNode*> out;
    for (const auto& a : n.args)
      if (a.is_term() || a.construct != "Annotation") out.push_back(&a);
    return out;
  }

  void pairwise_or_all(const OwlNode& n, const std::vector<const OwlNode*>& ops, const std::string& pair_property,
                       const std::string& all_class, const std::string& all_property) {
    if (ops.size() < 2) fail(n, n.construct + " needs at least two arguments");
    if (ops.size() == 2 || all_class.empty()) {
      for (std::size_t i = 0; i + 1 < ops.size(); ++i) emit(term(*ops[i]), pair_property, term(*ops[i + 1]), n);
      return;
    }
    OwlNode members{"members", {}, {}, n.line};
    for (const OwlNode* o : ops) members.args.push_back(*o);
    Term x = typed(kOwl + all_class, n);
    emit(x, kOwl + all_property, list(members, 0), n);
  }

  void axiom(const OwlNode& n) {
    const std::string& c = n.construct;
    const std::vector<const OwlNode*> ops = operands(n);
    auto need = [&](std::size_t k) {
      if (ops.size() != k) fail(n, c + " takes " + std::to_string(k) + " arguments, not " + std::to_string(ops.size()));
    };
    static const std::map<std::string, std::string> kDeclared = {{"Class", kOwl + "Class"},
                                                                 {"ObjectProperty", kOwl + "ObjectProperty"},
                                                                 {"DataProperty", kOwl + "DatatypeProperty"},
                                                                 {"AnnotationProperty", kOwl + "AnnotationProperty"},
                                                                 {"NamedIndividual", kOwl + "NamedIndividual"},
                                                                 {"Datatype", kRdfs + "Datatype"}};
    if (c == "Declaration") {
      need(1);
      const auto it = kDeclared.find(ops[0]->construct);
      if (it == kDeclared.end() || ops[0]->args.size() != 1 || !ops[0]->args[0].is_term())
        fail(n,
             "Declaration takes one entity: Class(...), ObjectProperty(...), DataProperty(...), "
             "AnnotationProperty(...), NamedIndividual(...) or Datatype(...)");
      emit(ops[0]->args[0].term, kRdf + "type", iri(it->second), n);
      return;
    }
    static const std::map<std::string, std::string> kBinary = {{"SubClassOf", kRdfs + "subClassOf"},
                                                               {"SubDataPropertyOf", kRdfs + "subPropertyOf"},
                                                               {"SubAnnotationPropertyOf", kRdfs + "subPropertyOf"},
                                                               {"InverseObjectProperties", kOwl + "inverseOf"},
                                                               {"ObjectPropertyDomain", kRdfs + "domain"},
                                                               {"ObjectPropertyRange", kRdfs + "range"},
                                                               {"DataPropertyDomain", kRdfs + "domain"},
                                                               {"DataPropertyRange", kRdfs + "range"},
                                                               {"AnnotationPropertyDomain", kRdfs + "domain"},
                                                               {"AnnotationPropertyRange", kRdfs + "range"},
                                                               {"DatatypeDefinition", kOwl + "equivalentClass"}};
    if (const auto it = kBinary.find(c); it != kBinary.end()) {
      need(2);
      emit(term(*ops[0]), it->second, term(*ops[1]), n);
      return;
    }
    if (c == "SubObjectPropertyOf") {
      need(2);
      if (!ops[0]->is_term() && ops[0]->construct == "ObjectPropertyChain")
        emit(term(*ops[1]), kOwl + "propertyChainAxiom", list(*ops[0], 0), n);
      else
        emit(term(*ops[0]), kRdfs + "subPropertyOf", term(*ops[1]), n);
      return;
    }
    if (c == "DisjointUnion") {
      if (ops.size() < 3) fail(n, "DisjointUnion takes a class and at least two class expressions");
      OwlNode members{"members", {}, {}, n.line};
      for (std::size_t i = 1; i < ops.size(); ++i) members.args.push_back(*ops[i]);
      emit(term(*ops[0]), kOwl + "disjointUnionOf", list(members, 0), n);
      return;
    }
    if (c == "EquivalentClasses") return pairwise_or_all(n, ops, kOwl + "equivalentClass", "", "");
    if (c == "EquivalentObjectProperties" || c == "EquivalentDataProperties")
      return pairwise_or_all(n, ops, kOwl + "equivalentProperty", "", "");
    if (c == "DisjointClasses") return pairwise_or_all(n, ops, kOwl + "disjointWith", "AllDisjointClasses", "members");
    if (c == "DisjointObjectProperties" || c == "DisjointDataProperties")
      return pairwise_or_all(n, ops, kOwl + "propertyDisjointWith", "AllDisjointProperties", "members");
    if (c == "SameIndividual") return pairwise_or_all(n, ops, kOwl + "sameAs", "", "");
    if (c == "DifferentIndividuals") return pairwise_or_all(n, ops, kOwl + "differentFrom", "AllDifferent", "members");
    static const std::map<std::string, std::string> kCharacteristic = {
        {"FunctionalObjectProperty", "FunctionalProperty"},
        {"FunctionalDataProperty", "FunctionalProperty"},
        {"InverseFunctionalObjectProperty", "InverseFunctionalProperty"},
        {"ReflexiveObjectProperty", "ReflexiveProperty"},
        {"IrreflexiveObjectProperty", "IrreflexiveProperty"},
        {"SymmetricObjectProperty", "SymmetricProperty"},
        {"AsymmetricObjectProperty", "AsymmetricProperty"},
        {"TransitiveObjectProperty", "TransitiveProperty"}};
    if (const auto it = kCharacteristic.find(c); it != kCharacteristic.end()) {
      need(1);
      emit(term(*ops[0]), kRdf + "type", iri(kOwl + it->second), n);
      return;
    }
    if (c == "ClassAssertion") {
      need(2);
      emit(term(*ops[1]), kRdf + "type", term(*ops[0]), n);
      return;
    }
    if (c == "ObjectPropertyAssertion" || c == "DataPropertyAssertion") {
      need(3);
      if (!ops[0]->is_term() && ops[0]->construct == "ObjectInverseOf" && ops[0]->args.size() == 1)
        emit(term(*ops[2]), term(ops[0]->args[0]), term(*ops[1]), n);
      else
        emit(term(*ops[1]), term(*ops[0]), term(*ops[2]), n);
      return;
    }
    if (c == "NegativeObjectPropertyAssertion" || c == "NegativeDataPropertyAssertion") {
      need(3);
      Term x = typed(kOwl + "NegativePropertyAssertion", n);
      emit(x, kOwl + "sourceIndividual", term(*ops[1]), n);
      emit(x, kOwl + "assertionProperty", term(*ops[0]), n);
      emit(x, kOwl + (c == "NegativeObjectPropertyAssertion" ? "targetIndividual" : "targetValue"), term(*ops[2]), n);
      return;
    }
    if (c == "AnnotationAssertion") {
      need(3);
      emit(term(*ops[1]), term(*ops[0]), term(*ops[2]), n);
      return;
    }
    if (c == "HasKey") {
      // HasKey(C (object properties) (data properties)): the two groups arrive as nodes without a construct
      // name from OWL Functional Syntax, as their elements from OWL/XML; either way every property is a key.
      if (ops.empty()) fail(n, "HasKey takes a class and its key properties");
      OwlNode keys{"keys", {}, {}, n.line};
      for (std::size_t i = 1; i < ops.size(); ++i) {
        if (ops[i]->construct == "()") {
          for (const auto& k : ops[i]->args) keys.args.push_back(k);
        } else {
          keys.args.push_back(*ops[i]);
        }
      }
      emit(term(*ops[0]), kOwl + "hasKey", list(keys, 0), n);
      return;
    }
    if (c == "DLSafeRule") return;  // SWRL: no OWL 2 RDF mapping; nothing in ezskiros reads rules
    fail(n, "'" + c + "' is not an OWL 2 axiom");
  }
};

}  // namespace

void map_owl_to_rdf(const OwlNode& ontology, RdfGraph& graph) {
  Mapper(graph).ontology(ontology);
}

}  // namespace ezs::ontology
