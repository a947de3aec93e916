#include "ezskiros/codegen/header_writer.hpp"

#include <algorithm>
#include <cstdio>
#include <queue>
#include <sstream>

#include "ezskiros/codegen/cpp_text.hpp"
#include "ezskiros/ontology/rdf_graph.hpp"

namespace ezs::codegen {

using ontology::ClassInfo;
using ontology::Diagnostics;
using ontology::OntologyModel;
using ontology::PropertyInfo;
using ontology::PropertyKind;
using ontology::split_iri;
using ontology::TypeConstraint;
namespace vocab = ontology::vocab;

namespace {

const char* const kOnceSentinel =
    "ezs_namespace_is_generated_by_one_header_only__see_ontology_codegen_md_overlapping_ontologies";

/// `Template<A, B, ...>` over the names, in their order: type_list, union_of and intersection_of are all written so.
template <class Names>
std::string template_of(const std::string& name, const Names& args) {
  std::string out = name + "<";
  const char* sep = "";
  for (const auto& a : args) {
    out += sep;
    out += a;
    sep = ", ";
  }
  return out + ">";
}

std::string quoted(const std::string& s) {
  return cpp_string_literal(s);
}

/// rdfs:comment as a one-line doc comment, so clangd shows it on hover.
std::string doc_line(const std::string& text, const std::string& indent) {
  std::string one = cpp_comment_text(text);
  while (!one.empty() && one.front() == ' ') one.erase(0, 1);
  if (one.size() > 200) {
    // Cut at a character boundary, never inside a UTF-8 sequence or a <U+XXXX> marker.
    std::size_t cut = 197;
    while (cut > 0 && (static_cast<unsigned char>(one[cut]) & 0xC0) == 0x80) --cut;
    const auto open = one.rfind('<', cut);
    if (open != std::string::npos && one.find('>', open) >= cut) cut = open;
    one = one.substr(0, cut) + "...";
  }
  return one.empty() ? std::string() : indent + "/// " + one + "\n";
}

const std::map<std::string, std::string>& xsd_types() {
  static const std::map<std::string, std::string> m = {{"string", "string"},
                                                       {"normalizedString", "string"},
                                                       {"token", "string"},
                                                       {"float", "float_"},
                                                       {"double", "double_"},
                                                       {"decimal", "decimal"},
                                                       {"int", "int_"},
                                                       {"integer", "integer"},
                                                       {"long", "long_"},
                                                       {"short", "integer"},
                                                       {"byte", "integer"},
                                                       {"nonNegativeInteger", "integer"},
                                                       {"positiveInteger", "integer"},
                                                       {"negativeInteger", "integer"},
                                                       {"nonPositiveInteger", "integer"},
                                                       {"unsignedInt", "integer"},
                                                       {"unsignedLong", "integer"},
                                                       {"boolean", "boolean"},
                                                       {"dateTime", "date_time"},
                                                       {"anyURI", "any_uri"}};
  return m;
}

class Writer {
 public:
  Writer(const OntologyModel& m, const CppNames& n, const HeaderOptions& o, Diagnostics& d)
      : model_(m), names_(n), opt_(o), diag_(d) {
    outer_ = opt_.outer_namespace.empty() ? std::string() : "::" + opt_.outer_namespace;
    set_ns_ = "ezs_gen_" + cpp_identifier(opt_.set_name);
  }

  std::string run() {
    banner();
    out_ << "#pragma once\n\n#include <cstdint>\n#include <string_view>\n\n#include <ezskiros/onto/vocabulary.hpp>\n\n";
    open_outer();
    set_struct();
    forward_declarations();
    // The section lines are for readers of a large header, and where bench/compile/header_sections.sh cuts it
    // to measure what each section costs the compilers.
    out_ << "// ---- classes ----\n";
    classes();
    aliases();
    out_ << "// ---- properties ----\n";
    properties();
    out_ << "// ---- relation surface ----\n";
    surface();
    close_outer();
    value_restrictions();
    joins();
    return out_.str();
  }

 private:
  const OntologyModel& model_;
  const CppNames& names_;
  const HeaderOptions& opt_;
  Diagnostics& diag_;
  std::ostringstream out_;
  std::string outer_, set_ns_;
  std::vector<std::string> joins_;  // the IRIs of the classes with several parents, as classes() writes them

  std::string qualified(const CppName& n) const { return outer_ + "::" + n.ns + "::" + n.name; }
  std::string qualified(const std::string& property_iri) const { return qualified(names_.properties.at(property_iri)); }
  /// A class's C++ name. A typing axiom that names something the model has no class for (only a malformed
  /// input gets here: the builder turns every referenced class into one) constrains nothing.
  std::string qualified_class(const std::string& iri) const {
    auto it = names_.classes.find(model_.canonical(iri));
    if (it == names_.classes.end()) {
      diag_.warn({}, "<" + iri + "> is used as a class but is none; it constrains nothing");
      return "::ezs::thing";
    }
    return qualified(it->second);
  }

  void banner() {
    out_ << "// Generated by ezskiros-gen from";
    for (const auto& f : opt_.input_names) out_ << " " << cpp_comment_text(f);
    out_ << ". Do not edit: regenerate.\n";
    char fp[32];
    std::snprintf(fp, sizeof fp, "%016llx", static_cast<unsigned long long>(model_.fingerprint()));
    out_ << "// Ontology fingerprint " << fp << " (" << model_.classes.size() << " classes, "
         << model_.properties.size() << " properties).\n";
    for (const auto& r : names_.renamings) out_ << "// Renamed: " << cpp_comment_text(r) << "\n";
  }
  void open_outer() {
    if (!opt_.outer_namespace.empty()) out_ << "namespace " << opt_.outer_namespace << " {\n\n";
  }
  void close_outer() {
    if (!opt_.outer_namespace.empty()) out_ << "}  // namespace " << opt_.outer_namespace << "\n";
  }

  void set_struct() {
    char fp[32];
    std::snprintf(fp, sizeof fp, "0x%016llxull", static_cast<unsigned long long>(model_.fingerprint()));
    out_ << "namespace " << set_ns_ << " {\n"
         << "template <class ezs_Self>\nstruct relations;\n"
         << "/// The ontology set as a whole: the launcher compares its fingerprint with the ontology loaded at "
            "launch.\n"
         << "struct set {\n"
         << "  static constexpr std::string_view name = " << quoted(opt_.set_name) << ";\n"
         << "  static constexpr std::uint64_t fingerprint = " << fp << ";\n"
         << "  static constexpr std::size_t class_count = " << model_.classes.size() << ";\n"
         << "  static constexpr std::size_t property_count = " << model_.properties.size() << ";\n"
         << "  /// The relation members of a parameter whose class belongs to this set.\n"
         << "  template <class ezs_Self>\n  using surface = relations<ezs_Self>;\n"
         << "};\n"
         << "}  // namespace " << set_ns_ << "\n\n";
  }

  /// Forward declarations of the properties, by namespace in name order (inverse pairs name each other before
  /// both are defined), and each namespace's sentinel. Classes need none: they are written parents first and
  /// named only after their definitions.
  void forward_declarations() {
    std::map<std::string, std::vector<std::string>> by_ns;
    for (const auto& [iri, c] : model_.classes)
      if (model_.canonical(iri) == iri) by_ns[names_.classes.at(iri).ns];  // its namespace gets the sentinel
    for (const auto& [iri, p] : model_.properties)
      by_ns[names_.properties.at(iri).ns].push_back(names_.properties.at(iri).name);
    for (auto& [ns, ids] : by_ns) {
      std::sort(ids.begin(), ids.end());
      out_ << "namespace " << ns << " {\n";
      // Defined by every generated header that declares this namespace: two headers of overlapping
      // ontologies in one translation unit fail first here, with a name that says what to do, instead of
      // with hundreds of redefinitions.
      out_ << "struct " << kOnceSentinel << " {};\n";
      for (const auto& id : ids) out_ << "struct " << id << ";\n";
      out_ << "}  // namespace " << ns << "\n";
    }
    out_ << "\n";
  }

  std::vector<std::string> topological_classes() const {
    // Kahn's algorithm over canonical classes, ties broken by C++ name: deterministic, parents first.
    std::map<std::string, std::set<std::string>> parents;
    std::map<std::string, std::set<std::string>> children;
    std::set<std::string> nodes;
    for (const auto& [iri, c] : model_.classes) {
      const std::string& self = model_.canonical(iri);
      nodes.insert(self);
      for (const auto& p : c.parents) {
        const std::string& cp = model_.canonical(p);
        if (cp == self) continue;
        parents[self].insert(cp);
        children[cp].insert(self);
      }
    }
    auto key = [&](const std::string& iri) {
      const CppName& n = names_.classes.at(iri);
      return n.ns + "::" + n.name + "\x01" + iri;
    };
    std::map<std::string, std::string> ready;  // key -> iri
    std::map<std::string, std::size_t> waiting;
    for (const auto& n : nodes) {
      waiting[n] = parents[n].size();
      if (waiting[n] == 0) ready.emplace(key(n), n);
    }
    std::vector<std::string> order;
    while (!ready.empty()) {
      const std::string n = ready.begin()->second;
      ready.erase(ready.begin());
      order.push_back(n);
      for (const auto& c : children[n])
        if (--waiting[c] == 0) ready.emplace(key(c), c);
    }
    return order;  // complete: the builder rejected cycles
  }

  std::string current_ns_;
  void enter(const std::string& ns) {
    if (current_ns_ == ns) return;
    leave();
    out_ << "namespace " << ns << " {\n";
    current_ns_ = ns;
  }
  void leave() {
    if (!current_ns_.empty()) out_ << "}  // namespace " << current_ns_ << "\n";
    current_ns_.clear();
  }

  /// The inheritance edges (class, parent) that must be virtual. A parent that one class reaches through two
  /// of its children (cora:Robot is a sumo:Agent and a sumo:Device, both sumo:Objects) is one subobject only if
  /// both of those edges are virtual; otherwise std::derived_from would see an ambiguous base and say false.
  /// Every other edge is plain: virtual bases cost g++ seconds in a large header (docs/benchmarks.md).
  static std::set<std::pair<std::string, std::string>> virtual_edges(
      const std::map<std::string, std::set<std::string>>& parents) {
    std::set<std::pair<std::string, std::string>> edges;
    for (const auto& [cls, direct] : parents) {
      // Every ancestor of cls with the parents through which cls reaches it.
      std::map<std::string, std::set<std::string>> via;
      std::set<std::string> seen{cls};
      std::vector<std::string> todo{cls};
      while (!todo.empty()) {
        const std::string at = todo.back();
        todo.pop_back();
        const auto it = parents.find(at);
        if (it == parents.end()) continue;
        for (const auto& p : it->second) {
          via[p].insert(at);
          if (seen.insert(p).second) todo.push_back(p);
        }
      }
      for (const auto& [ancestor, children] : via)
        if (children.size() > 1)
          for (const auto& child : children) edges.emplace(child, ancestor);
    }
    return edges;
  }

  void classes() {
    const auto parents_of = codegen::group_parents(model_);
    const auto virtual_edge = virtual_edges(parents_of);
    for (const auto& iri : topological_classes()) {
      const CppName& n = names_.classes.at(iri);
      enter(n.ns);
      std::map<std::string, std::string> parents;  // C++ name -> IRI, in the order they are written
      if (auto it = parents_of.find(iri); it != parents_of.end())
        for (const auto& p : it->second) parents.emplace(qualified_class(p), p);
      const ClassInfo& info = model_.classes.at(iri);
      out_ << doc_line(info.comment, "");
      out_ << "struct " << n.name;
      const char* sep = " : ";
      for (const auto& [name, p] : parents) {
        out_ << sep << (virtual_edge.count({iri, p}) != 0 ? "virtual " : "") << name;
        sep = ", ";
      }
      // const char*, not std::string_view: a constant initialised without a constructor to evaluate (10,000
      // string_views cost the compilers seconds); ezs::iri_v and ezs::curie_v are the string_views.
      out_ << " {\n  static constexpr const char* iri = " << quoted(iri) << ";\n"
           << "  static constexpr const char* curie = " << quoted(model_.curie(iri)) << ";\n";
      // A class with one generated parent inherits the set from it (every class of a header is of its set):
      // a declaration fewer per class, which a 10,000-class header pays for. Two parents would make the name
      // ambiguous, so a class with several declares it again, as does a root.
      const bool one_parent = parents.size() == 1 && parents.begin()->first != "::ezs::thing";
      if (!one_parent) out_ << "  using ezs_set = " << outer_ << "::" << set_ns_ << "::set;\n";
      if (parents.size() == 1) {
        // The same parents as data, for subsumption over trace records (ezs::class_node_of).
        out_ << "  using ezs_parents = " << parents.begin()->first << ";\n";
      } else if (!parents.empty()) {
        std::vector<std::string> names;
        for (const auto& [name, p] : parents) names.push_back(name);
        out_ << "  using ezs_parents = " << template_of("::ezs::type_list", names) << ";\n";
        joins_.push_back(iri);
      }
      out_ << "};\n";
    }
    leave();
    out_ << "\n";
  }

  void aliases() {
    bool any = false;
    for (const auto& [iri, c] : model_.classes) {
      if (model_.canonical(iri) == iri) continue;
      const CppName& n = names_.classes.at(iri);
      enter(n.ns);
      out_ << "/// owl:equivalentClass " << cpp_comment_text(model_.curie(model_.canonical(iri))) << "\n";
      out_ << "using " << n.name << " = " << qualified_class(iri) << ";\n";
      any = true;
    }
    leave();
    if (any) out_ << "\n";
  }

  std::string class_constraint(const TypeConstraint& tc) const {
    if (tc.empty()) return "::ezs::thing";
    std::vector<std::string> axioms;
    for (const auto& axiom : tc) {
      std::set<std::string> members;
      for (const auto& c : axiom) members.insert(qualified_class(c));
      if (members.size() == 1) {
        axioms.push_back(*members.begin());
      } else {
        axioms.push_back(template_of("::ezs::union_of", members));
      }
    }
    std::sort(axioms.begin(), axioms.end());
    if (axioms.size() == 1) return axioms.front();
    return template_of("::ezs::intersection_of", axioms);
  }

  std::string datatype(const PropertyInfo& p) const {
    const TypeConstraint range = model_.effective_range(p.iri);
    if (range.empty()) return "::ezs::xsd::literal";
    std::set<std::string> types;
    for (const auto& axiom : range)
      for (const auto& dt : axiom) {
        auto [ns, local] = split_iri(dt);
        auto it = xsd_types().find(local);
        if (ns == vocab::xsd && it != xsd_types().end()) {
          types.insert("::ezs::xsd::" + it->second);
        } else {
          if (dt != std::string(vocab::rdfs) + "Literal")
            diag_.warn(p.where, "data property " + model_.curie(p.iri) + " has range <" + dt +
                                    ">, which ezskiros does not type; any literal is accepted");
          types.insert("::ezs::xsd::literal");
        }
      }
    if (types.size() != 1) {
      diag_.warn(p.where, "data property " + model_.curie(p.iri) + " has several datatypes; any literal is accepted");
      return "::ezs::xsd::literal";
    }
    return *types.begin();
  }

  std::string describe(const TypeConstraint& tc, bool data) const {
    if (tc.empty()) return data ? "any literal" : "owl:Thing";
    std::string out;
    for (const auto& axiom : tc) {
      if (!out.empty()) out += " and ";
      std::string u;
      for (const auto& c : axiom) u += (u.empty() ? "" : " or ") + model_.curie(c);
      out += u;
    }
    return out;
  }

  void properties() {
    std::map<std::string, std::vector<std::string>> by_ns;
    for (const auto& [iri, p] : model_.properties) by_ns[names_.properties.at(iri).ns].push_back(iri);
    for (auto& [ns, iris] : by_ns) {
      std::sort(iris.begin(), iris.end(), [&](const auto& a, const auto& b) {
        return names_.properties.at(a).name < names_.properties.at(b).name;
      });
      enter(ns);
      for (const auto& iri : iris) property(model_.properties.at(iri));
    }
    leave();
    out_ << "\n";
  }

  void property(const PropertyInfo& p) {
    const CppName& n = names_.properties.at(p.iri);
    const bool data = p.kind == PropertyKind::data;
    out_ << doc_line(p.comment, "");
    out_ << "/// "
         << cpp_comment_text(std::string(data ? "Data" : "Object") + " property: domain " +
                             describe(model_.effective_domain(p.iri), false) + ", range " +
                             describe(model_.effective_range(p.iri), data))
         << ".\n";
    out_ << "struct " << n.name << " : ::ezs::" << (data ? "data" : "object") << "_property {\n";
    if (!data) free_call_constructor(n.name);
    out_ << "  static constexpr const char* iri = " << quoted(p.iri) << ";\n"
         << "  static constexpr const char* curie = " << quoted(model_.curie(p.iri)) << ";\n"
         << "  using domain = " << class_constraint(model_.effective_domain(p.iri)) << ";\n"
         << "  using range = " << (data ? datatype(p) : class_constraint(model_.effective_range(p.iri))) << ";\n";
    // super, inverse and functional are written only where they differ from the base's defaults.
    if (!p.supers.empty()) {
      std::vector<std::string> supers;
      for (const auto& s : p.supers) supers.push_back(qualified(s));
      out_ << "  using super = " << template_of("::ezs::type_list", supers) << ";\n";
    }
    if (!p.inverse.empty()) out_ << "  using inverse = " << qualified(*p.inverse.begin()) << ";\n";
    if (p.functional) out_ << "  static constexpr bool functional = true;\n";
    out_ << "};\n";
  }

  /// `skiros::hasA(Object, GraspPose)`, the free-call spelling of `Object.hasA(GraspPose)`: a constructor of the
  /// property's own struct, so that a failed check reads "no matching function for call to 'skiros::hasA::hasA'"
  /// with the concept and both classes. Every name is qualified or reserved (ezs_): a property may be called
  /// `object_property` or `condition`.
  /// The body passes `this` to the base's constructor, whose type names the property: no template argument list
  /// per property, and one defaulted `::ezs::call_site` instead of a file and a line, both measured cheaper
  /// (docs/benchmarks.md#the-generated-header-by-section).
  void free_call_constructor(const std::string& name) {
    out_ << "  constexpr " << name << "() = default;\n"
         << "  template <class ezs_Subject, class ezs_Object>\n"
         << "    requires ::ezs::valid_relation<" << name << ", ezs_Subject, ezs_Object>\n"
         << "  constexpr " << name << "(const ezs_Subject& ezs_subject, const ezs_Object& ezs_object, "
         << "::ezs::call_site ezs_at = {})\n"
         << "      : ::ezs::object_property(this, ezs_subject, ezs_object, ezs_at) {}\n";
  }

  /// The classes with several parents, each as the IRIs of the classes it is subsumed by: an element of one is of
  /// each, so two classes neither of which is a subclass of the other can still have an element in common
  /// (ezs::set_joins, ezs::elements_can_be_both).
  void joins() {
    if (joins_.empty()) return;
    out_ << "\n// Classes with several parents, with every class they are subsumed by: where two classes that do not\n"
         << "// subsume each other meet.\ntemplate <>\nstruct ezs::set_joins<" << outer_ << "::" << set_ns_
         << "::set> {\n";
    std::string records;
    for (std::size_t i = 0; i < joins_.size(); ++i) {
      const auto& up = model_.ancestors(joins_[i]);
      out_ << "  static constexpr const char* join" << i << "[] = {" << quoted(joins_[i]);
      for (const auto& a : up)
        if (a != joins_[i]) out_ << ", " << quoted(a);
      out_ << "};\n";
      records +=
          (i == 0 ? "" : ", ") + std::string("{join") + std::to_string(i) + ", " + std::to_string(up.size()) + "}";
    }
    out_ << "  static constexpr ::ezs::class_join items[] = {" << records << "};\n"
         << "  static constexpr ::ezs::class_joins all{items, " << joins_.size() << "};\n"
         << "  static constexpr const ::ezs::class_joins* table = &all;\n};\n";
  }

  /// owl:allValuesFrom restrictions: one specialization of ezs::value_restriction per class that has one
  /// (itself or through an ancestor) and property it applies to (the restricted one or a sub-property),
  /// naming what the values must be for a subject of that class. Only classes under a restricted one are
  /// visited: the cost follows the restrictions, not the ontology's size.
  void value_restrictions() {
    std::set<std::string> restricted_classes, restricted_properties;
    for (const auto& [iri, c] : model_.classes)
      for (const auto& [p, tc] : c.value_restrictions) {
        restricted_classes.insert(model_.canonical(iri));
        restricted_properties.insert(p);
      }
    if (restricted_classes.empty()) return;
    std::vector<std::string> properties;  // object properties a restriction applies to
    for (const auto& [iri, p] : model_.properties) {
      if (p.kind != PropertyKind::object || names_.properties.count(iri) == 0) continue;
      for (const auto& r : restricted_properties)
        if (model_.is_subproperty(iri, r)) {
          properties.push_back(iri);
          break;
        }
    }
    out_ << "\n// owl:allValuesFrom restrictions: what a property's values must be for subjects of a class.\n";
    for (const auto& [iri, c] : model_.classes) {
      if (names_.classes.count(iri) == 0 || model_.canonical(iri) != iri) continue;
      const auto& anc = model_.ancestors(iri);
      if (std::none_of(anc.begin(), anc.end(), [&](const std::string& a) { return restricted_classes.count(a) != 0; }))
        continue;
      for (const auto& p : properties) {
        const TypeConstraint tc = model_.value_restriction(iri, p);
        if (tc.empty()) continue;
        out_ << "template <>\nstruct ezs::value_restriction<" << qualified(p) << ", " << qualified_class(iri)
             << "> {\n  using type = " << class_constraint(tc) << ";\n};\n";
      }
    }
  }

  /// Members per part of the relation surface. g++ parses a class's member templates in time quadratic in their
  /// number (each is looked up among those before it): 5,000 members in one class took it 4 s, in parts of 100
  /// half a second (docs/benchmarks.md). clang++ is linear either way.
  static constexpr std::size_t kSurfacePart = 100;

  void surface() {
    // One member per property, inherited by every parameter whose class belongs to this set through
    // ezs::subject<Class> (one instantiation per class, not per parameter), in parts of kSurfacePart members that
    // `relations` inherits. The requires-clause makes the compiler reject an illegal relation at the user's line
    // and print the concept and both types.
    out_ << "namespace " << set_ns_ << " {\n";
    std::vector<std::pair<std::string, std::string>> members;  // member name, iri
    for (const auto& [iri, member] : names_.members) members.emplace_back(member, iri);
    std::sort(members.begin(), members.end());
    const std::size_t parts = std::max<std::size_t>(1, (members.size() + kSurfacePart - 1) / kSurfacePart);
    for (std::size_t part = 0; part < parts; ++part) {
      out_ << "template <class ezs_Self>\nstruct relations_part" << part << " {\n";
      const std::size_t end = std::min(members.size(), (part + 1) * kSurfacePart);
      for (std::size_t i = part * kSurfacePart; i < end; ++i) surface_member(members[i].first, members[i].second);
      out_ << "};\n";
    }
    out_ << "template <class ezs_Self>\nstruct relations";
    for (std::size_t part = 0; part < parts; ++part)
      out_ << (part == 0 ? " : " : ", ") << "relations_part" << part << "<ezs_Self>";
    out_ << " {};\n}  // namespace " << set_ns_ << "\n";
  }

  void surface_member(const std::string& member, const std::string& iri) {
    const PropertyInfo& p = model_.properties.at(iri);
    const std::string q = qualified(iri);
    out_ << "  /// "
         << cpp_comment_text(model_.curie(iri) + ": " + describe(model_.effective_domain(iri), false) + " -> " +
                             describe(model_.effective_range(iri), p.kind == PropertyKind::data))
         << "\n";
    if (p.kind == PropertyKind::object) {
      out_ << "  template <class ezs_Object>\n"
           << "    requires ::ezs::valid_relation<" << q << ", ezs_Self, ezs_Object>\n"
           << "  constexpr auto " << member << "(const ezs_Object& ezs_object, ::ezs::call_site ezs_at = {}) const {\n"
           << "    return static_cast<const ezs_Self&>(*this).template ezs_relate<" << q << ">(ezs_object, ezs_at);\n"
           << "  }\n";
    } else {
      // A template (ezs_S = ezs_Self) so that the constraint is checked at the call, when Self is complete.
      out_ << "  template <class ezs_S = ezs_Self>\n"
           << "    requires ::ezs::valid_data_subject<" << q << ", ezs_S>\n"
           << "  constexpr auto " << member << "(::ezs::call_site ezs_at = {}) const {\n"
           << "    return static_cast<const ezs_S&>(*this).template ezs_data<" << q << ">(ezs_at);\n"
           << "  }\n";
    }
  }
};

}  // namespace

std::map<std::string, std::set<std::string>> group_parents(const OntologyModel& model) {
  std::map<std::string, std::set<std::string>> out;
  for (const auto& [member, c] : model.classes) {
    const std::string& self = model.canonical(member);
    for (const auto& p : c.parents)
      if (model.canonical(p) != self) out[self].insert(model.canonical(p));
  }
  return out;
}

std::string write_digest(const OntologyModel& model, const HeaderOptions& options) {
  std::ostringstream out;
  out << "// Generated by ezskiros-gen: the typing of every entity of the '" << cpp_comment_text(options.set_name)
      << "' set, for drift checks at launch. Do not edit.\n#pragma once\n\n#include <ezskiros/onto/digest.hpp>\n\n";
  const std::string ns = "ezs_gen_" + cpp_identifier(options.set_name);
  char fp[32];
  std::snprintf(fp, sizeof fp, "0x%016llxull", static_cast<unsigned long long>(model.fingerprint()));
  // The header of the same run, by its file name (options.set_name is a name: generate.cpp checks it).
  out << "#include \"" << options.set_name << ".hpp\"\n\n";
  if (!options.outer_namespace.empty()) out << "namespace " << options.outer_namespace << " {\n";
  out << "namespace " << ns << " {\ninline constexpr unsigned long long digest_fingerprint = " << fp << ";\n"
      << "static_assert(set::fingerprint == digest_fingerprint,\n"
      << "              \"this digest and the header beside it come from different ontologies: regenerate them\");\n"
      << "inline constexpr ::ezs::entity_digest digest[] = {\n";
  auto entry = [&](const std::string& iri) {
    out << "    {" << quoted(iri) << ", " << quoted(model.curie(iri)) << ", " << quoted(model.typing(iri, false))
        << ", " << quoted(model.typing(iri, true)) << "},\n";
  };
  for (const auto& [iri, c] : model.classes) entry(iri);
  for (const auto& [iri, p] : model.properties) entry(iri);
  out << "};\n}  // namespace " << ns << "\n";
  if (!options.outer_namespace.empty()) out << "}  // namespace " << options.outer_namespace << "\n";
  return out.str();
}

std::string write_header(const OntologyModel& model, const CppNames& names, const HeaderOptions& options,
                         Diagnostics& diag) {
  return Writer(model, names, options, diag).run();
}

}  // namespace ezs::codegen
