#include "ezskiros/ontology/ontology_builder.hpp"

#include "ezskiros/ontology/limits.hpp"

#include <algorithm>
#include <functional>
#include <initializer_list>
#include <unordered_map>

#include "ezskiros/ontology/prefixes.hpp"

namespace ezs::ontology {

namespace {

const std::string kRdf = vocab::rdf;
const std::string kRdfs = vocab::rdfs;
const std::string kOwl = vocab::owl;
const std::string kXsd = vocab::xsd;
const std::string kType = kRdf + "type";

class Builder {
 public:
  Builder(const std::vector<RdfGraph>& graphs, Diagnostics& diag) : graphs_(graphs), diag_(diag) {}

  OntologyModel run() {
    for (const auto& g : graphs_) reject_oversized(g);
    for (const auto& g : graphs_) index_blanks(g);
    for (const auto& g : graphs_) declarations(g);
    for (const auto& g : graphs_) axioms(g);
    settle_property_kinds();
    close_references();
    model_.finish();
    reject_subclass_cycles();
    assign_prefixes(model_, diag_);
    return std::move(model_);
  }

 private:
  const std::vector<RdfGraph>& graphs_;
  Diagnostics& diag_;
  std::set<std::string> lower_case_class_files_;  // files already warned about owl:class
  OntologyModel model_;
  std::unordered_map<std::string, std::vector<const Triple*>> blank_;  // blank subject -> its triples
  // Classes and properties referenced before (or without) a declaration, with the first place and why.
  struct Reference {
    SourceLoc where;
    std::string role;   // "the domain of"
    std::string other;  // the IRI the role is about
  };
  std::map<std::string, Reference> class_refs_;
  std::set<std::string> data_declared_, object_declared_;

  /// An IRI longer than this names nothing a person wrote; refusing it keeps names and generated headers sane.
  static constexpr std::size_t kMaxIri = limits::iri_bytes;
  static void reject_oversized(const RdfGraph& g) {
    for (const auto& t : g.triples)
      for (const Term* term : {&t.subject, &t.predicate, &t.object})
        if (!term->is_literal() && term->value.size() > kMaxIri)
          throw InputError({g.file, t.line}, "an IRI of " + std::to_string(term->value.size()) +
                                                 " bytes is longer than ezskiros accepts (" + std::to_string(kMaxIri) +
                                                 ")");
  }

  void index_blanks(const RdfGraph& g) {
    for (const auto& t : g.triples)
      if (t.subject.is_blank()) blank_[t.subject.value].push_back(&t);
  }

  ClassInfo& klass(const std::string& iri, const SourceLoc& where) {
    auto [it, inserted] = model_.classes.try_emplace(iri);
    if (inserted) {
      it->second.iri = iri;
      it->second.where = where;
    }
    return it->second;
  }
  PropertyInfo& property(const std::string& iri, const SourceLoc& where) {
    auto [it, inserted] = model_.properties.try_emplace(iri);
    if (inserted) {
      it->second.iri = iri;
      it->second.where = where;
    }
    return it->second;
  }

  void declarations(const RdfGraph& g) {
    for (const auto& t : g.triples) {
      if (t.predicate.value != kType || !t.object.is_iri()) continue;
      const SourceLoc where{g.file, t.line};
      const std::string& type = t.object.value;
      if (t.subject.is_blank()) continue;  // restrictions, anonymous classes: not modelled
      const std::string& s = t.subject.value;
      if (type == kOwl + "Ontology") {
        model_.ontologies.push_back({s, g.file});
      } else if (type == kOwl + "Class" || type == kRdfs + "Class" || type == kOwl + "class") {
        // owl:class (lower case) is not OWL, but SkiROS2 writes it for skill classes in every scene it saves:
        // read as owl:Class, said once per file.
        if (type == kOwl + "class" && lower_case_class_files_.insert(g.file).second)
          diag_.warn(where,
                     "'owl:class' (lower case) is not OWL; read as owl:Class here and in the rest of this "
                     "file (SkiROS2 writes it when it saves a scene); write owl:Class");
        ClassInfo& c = klass(s, where);
        if (!c.declared) c.where = where;
        c.declared = true;
      } else if (type == kOwl + "ObjectProperty") {
        declare_property(s, where).kind = PropertyKind::object;
        object_declared_.insert(s);
      } else if (type == kOwl + "DatatypeProperty") {
        declare_property(s, where).kind = PropertyKind::data;
        data_declared_.insert(s);
      } else if (type == kOwl + "FunctionalProperty") {
        declare_property(s, where).functional = true;
      } else if (type == kOwl + "TransitiveProperty" || type == kOwl + "SymmetricProperty" ||
                 type == kOwl + "AsymmetricProperty" || type == kOwl + "InverseFunctionalProperty" ||
                 type == kOwl + "ReflexiveProperty" || type == kOwl + "IrreflexiveProperty") {
        declare_property(s, where);
        object_declared_.insert(s);
      } else if (type == kRdf + "Property") {
        declare_property(s, where);
      } else if (type == kOwl + "AnnotationProperty" || type == kOwl + "NamedIndividual" || is_w3c_vocabulary(type)) {
        if (type == kOwl + "NamedIndividual") individual(s, where);
      } else {
        // An individual's class is not a class reference of the ontology: a scene's unknown class is reported
        // by the scene checks, not silently added here.
        individual(s, where).types.insert(type);
      }
    }
  }

  PropertyInfo& declare_property(const std::string& iri, const SourceLoc& where) {
    PropertyInfo& p = property(iri, where);
    if (!p.declared) p.where = where;
    p.declared = true;
    return p;
  }

  IndividualInfo& individual(const std::string& iri, const SourceLoc& where) {
    auto [it, inserted] = model_.individuals.try_emplace(iri);
    if (inserted) {
      it->second.iri = iri;
      it->second.where = where;
    }
    return it->second;
  }

  void reference_class(const std::string& iri, const SourceLoc& where, const std::string& role,
                       const std::string& other) {
    if (is_w3c_vocabulary(iri)) return;
    class_refs_.try_emplace(iri, Reference{where, role, other});
  }

  /// The named classes of a class expression: a class IRI, or an owl:unionOf of class IRIs. Anything
  /// else (restrictions, intersections, complements) yields nothing: not modelled.
  std::optional<std::vector<std::string>> named_classes(const Term& t) const {
    if (t.is_iri()) return std::vector<std::string>{t.value};
    if (!t.is_blank()) return std::nullopt;
    auto it = blank_.find(t.value);
    if (it == blank_.end()) return std::nullopt;
    for (const Triple* u : it->second)
      if (u->predicate.value == kOwl + "unionOf") return list_of_iris(u->object);
    return std::nullopt;
  }

  /// An owl:Restriction with owl:onProperty P and one of `quantifiers` (owl:allValuesFrom, ...) naming a class or
  /// a union of them: (P, the classes).
  std::optional<std::pair<std::string, std::vector<std::string>>> restriction(
      const Term& t, std::initializer_list<const char*> quantifiers) const {
    if (!t.is_blank()) return std::nullopt;
    auto it = blank_.find(t.value);
    if (it == blank_.end()) return std::nullopt;
    std::optional<std::string> on;
    std::optional<std::vector<std::string>> filler;
    for (const Triple* u : it->second) {
      const std::string& p = u->predicate.value;
      if (p == kOwl + "onProperty" && u->object.is_iri()) on = u->object.value;
      for (const char* q : quantifiers)
        if (p == kOwl + q) filler = named_classes(u->object);
    }
    if (!on || !filler || filler->empty()) return std::nullopt;
    return std::pair{*on, *filler};
  }
  /// What the values of P may be (owl:allValuesFrom). Other restrictions say what must exist, not what may.
  std::optional<std::pair<std::string, std::vector<std::string>>> all_values_from(const Term& t) const {
    return restriction(t, {"allValuesFrom"});
  }
  /// The classes a restriction relates its class to by P, whatever it says of them (ClassInfo::class_relations).
  std::optional<std::pair<std::string, std::vector<std::string>>> class_relation(const Term& t) const {
    return restriction(t, {"someValuesFrom", "allValuesFrom", "onClass"});
  }

  std::optional<std::vector<std::string>> list_of_iris(const Term& head) const {
    std::vector<std::string> out;
    Term cur = head;
    std::set<std::string> seen;
    while (!(cur.is_iri() && cur.value == kRdf + "nil")) {
      if (!cur.is_blank() || !seen.insert(cur.value).second) return std::nullopt;
      auto it = blank_.find(cur.value);
      if (it == blank_.end()) return std::nullopt;
      std::optional<Term> first, rest;
      for (const Triple* u : it->second) {
        if (u->predicate.value == kRdf + "first") first = u->object;
        if (u->predicate.value == kRdf + "rest") rest = u->object;
      }
      if (!first || !rest || !first->is_iri()) return std::nullopt;
      out.push_back(first->value);
      cur = *rest;
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  void axioms(const RdfGraph& g) {
    for (const auto& t : g.triples) {
      if (!t.subject.is_iri()) continue;
      const SourceLoc where{g.file, t.line};
      const std::string& s = t.subject.value;
      const std::string& p = t.predicate.value;
      if (p == kRdfs + "subClassOf") {
        ClassInfo& c = klass(s, where);
        if (t.object.is_iri() && t.object.value != kOwl + "Thing") {
          c.parents.insert(t.object.value);
          c.parent_where.try_emplace(t.object.value, where);
          reference_class(t.object.value, where, "a super-class of", s);
        } else {
          if (auto r = class_relation(t.object)) {
            c.class_relations[r->first].insert(r->second.begin(), r->second.end());
          }
          if (auto r = all_values_from(t.object)) {
            TypeConstraint& tc = c.value_restrictions[r->first];
            if (std::find(tc.begin(), tc.end(), r->second) == tc.end()) tc.push_back(r->second);
            property(r->first, where);
            for (const auto& f : r->second) reference_class(f, where, "the owl:allValuesFrom of a restriction on", s);
          }
        }
      } else if (p == kOwl + "equivalentClass" && t.object.is_iri()) {
        klass(s, where).equivalent.insert(t.object.value);
        klass(t.object.value, where).equivalent.insert(s);
        reference_class(t.object.value, where, "equivalent to", s);
      } else if (p == kOwl + "disjointWith" && t.object.is_iri()) {
        klass(s, where).disjoint.insert(t.object.value);
        klass(t.object.value, where).disjoint.insert(s);
        reference_class(t.object.value, where, "disjoint with", s);
      } else if (p == kRdfs + "subPropertyOf" && t.object.is_iri()) {
        property(s, where).supers.insert(t.object.value);
        property(t.object.value, where);
      } else if (p == kRdfs + "domain" || p == kRdfs + "range") {
        const bool is_domain = p == kRdfs + "domain";
        auto classes = named_classes(t.object);
        if (!classes) continue;  // a restriction or intersection: not modelled
        PropertyInfo& prop = property(s, where);
        TypeConstraint& tc = is_domain ? prop.domain : prop.range;
        if (std::find(tc.begin(), tc.end(), *classes) == tc.end()) tc.push_back(*classes);
        for (const auto& c : *classes) {
          if (!is_domain && c.rfind(kXsd, 0) == 0) continue;
          if (!is_domain && c == kRdfs + "Literal") continue;
          reference_class(c, where, is_domain ? "the domain of" : "the range of", s);
        }
      } else if (p == kOwl + "inverseOf" && t.object.is_iri()) {
        property(s, where).inverse.insert(t.object.value);
        property(t.object.value, where).inverse.insert(s);
      } else if (p == kRdfs + "comment" && t.object.is_literal()) {
        if (auto c = model_.classes.find(s); c != model_.classes.end() && c->second.comment.empty())
          c->second.comment = t.object.value;
        if (auto q = model_.properties.find(s); q != model_.properties.end() && q->second.comment.empty())
          q->second.comment = t.object.value;
      }
    }
  }

  static bool is_datatype(const std::string& iri) { return iri.rfind(kXsd, 0) == 0 || iri == kRdfs + "Literal"; }

  void settle_property_kinds() {
    // Undeclared kinds: a datatype range makes a data property; otherwise inherit from a super-property.
    for (auto& [iri, p] : model_.properties) {
      if (object_declared_.count(iri) || data_declared_.count(iri)) continue;
      bool datatype_range = false;
      for (const auto& axiom : p.range)
        for (const auto& c : axiom) datatype_range |= is_datatype(c);
      if (datatype_range) p.kind = PropertyKind::data;
    }
    bool changed = true;
    for (int rounds = 0; changed && rounds < 64; ++rounds) {
      changed = false;
      for (auto& [iri, p] : model_.properties) {
        if (object_declared_.count(iri) || data_declared_.count(iri)) continue;
        for (const auto& s : p.supers) {
          auto sp = model_.properties.find(s);
          if (sp != model_.properties.end() && sp->second.kind == PropertyKind::data && p.kind != PropertyKind::data) {
            p.kind = PropertyKind::data;
            changed = true;
          }
        }
      }
    }
    // Object property ranges name classes, data property ranges datatypes; a mix is reported and dropped.
    for (auto& [iri, p] : model_.properties) {
      for (auto& axiom : p.range) {
        const bool any_dt = std::any_of(axiom.begin(), axiom.end(), is_datatype);
        if (p.kind == PropertyKind::object && any_dt) {
          diag_.warn(p.where, "object property <" + iri + "> has a datatype range; the range is ignored");
          axiom.clear();
        }
      }
      p.range.erase(std::remove_if(p.range.begin(), p.range.end(), [](const auto& a) { return a.empty(); }),
                    p.range.end());
    }
  }

  void close_references() {
    Diagnostics silent;
    assign_prefixes(model_, silent);  // CURIEs in the messages below; reassigned once all classes exist
    for (const auto& [iri, ref] : class_refs_) {
      if (model_.properties.count(iri) && !model_.classes.count(iri)) continue;
      auto it = model_.classes.find(iri);
      if (it != model_.classes.end() && it->second.declared) continue;
      // Only data ranges may be datatypes; a class reference that is a datatype is left to the property.
      diag_.warn(ref.where, "<" + iri + "> is " + ref.role + " " + model_.curie(ref.other) +
                                " but no file declares it as a class; treating it as a class");
      klass(iri, ref.where);
    }
  }

  void reject_subclass_cycles() {
    // Over the equivalence-merged graph: A ⊑ B ⊑ A is a cycle even though OWL would make them equivalent;
    // C++ inheritance cannot express it, and it is nearly always a mistake. Iterative: hierarchies are deep.
    std::map<std::string, std::vector<std::pair<std::string, SourceLoc>>> up;
    for (const auto& [iri, c] : model_.classes)
      for (const auto& parent : c.parents) {
        const std::string& from = model_.canonical(iri);
        const std::string& to = model_.canonical(parent);
        if (from != to) up[from].emplace_back(to, c.parent_where.count(parent) ? c.parent_where.at(parent) : c.where);
      }
    enum class Mark { none, active, done };
    std::map<std::string, Mark> mark;
    struct Frame {
      std::string node;
      std::size_t next = 0;
    };
    for (const auto& [start, unused] : model_.classes) {
      const std::string& root = model_.canonical(start);
      if (mark[root] != Mark::none) continue;
      std::vector<Frame> stack{{root}};
      mark[root] = Mark::active;
      while (!stack.empty()) {
        Frame& f = stack.back();
        const auto& edges = up[f.node];
        if (f.next == edges.size()) {
          mark[f.node] = Mark::done;
          stack.pop_back();
          continue;
        }
        const std::string to = edges[f.next].first;
        const SourceLoc via = edges[f.next].second;
        ++f.next;
        if (mark[to] == Mark::active) {
          Diagnostics silent;
          assign_prefixes(model_, silent);  // readable names in the message
          std::string cycle;
          auto it = std::find_if(stack.begin(), stack.end(), [&](const Frame& x) { return x.node == to; });
          for (; it != stack.end(); ++it) cycle += model_.curie(it->node) + " ⊑ ";
          throw InputError(via, "cycle in rdfs:subClassOf: " + cycle + model_.curie(to));
        }
        if (mark[to] == Mark::none) {
          mark[to] = Mark::active;
          stack.push_back({to});
        }
      }
    }
  }
};

}  // namespace

OntologyModel build_model(const std::vector<RdfGraph>& graphs, Diagnostics& diag) {
  return Builder(graphs, diag).run();
}

}  // namespace ezs::ontology
