#include "ezskiros/ontology/ontology_model.hpp"

#include <algorithm>
#include <functional>

#include "ezskiros/ontology/rdf_graph.hpp"

namespace ezs::ontology {

std::pair<std::string, std::string> split_iri(const std::string& iri) {
  auto cut = iri.rfind('#');
  if (cut == std::string::npos) cut = iri.rfind('/');
  if (cut == std::string::npos) cut = iri.rfind(':');
  if (cut == std::string::npos) return {std::string(), iri};
  return {iri.substr(0, cut + 1), iri.substr(cut + 1)};
}

bool is_w3c_vocabulary(const std::string& iri) {
  return iri.rfind("http://www.w3.org/", 0) == 0;
}

const std::string& OntologyModel::canonical(const std::string& iri) const {
  const auto it = canonical_.find(iri);
  return it == canonical_.end() ? iri : it->second;
}

void OntologyModel::finish() {
  // Union-find over named owl:equivalentClass; the smallest IRI of a group represents it.
  std::map<std::string, std::string> parent;
  // Iterative, with path compression: a chain of 100,000 equivalences must not recurse 100,000 deep.
  auto find = [&](const std::string& x) -> std::string {
    std::string root = x;
    for (auto it = parent.find(root); it != parent.end() && it->second != root; it = parent.find(root))
      root = it->second;
    for (std::string at = x; at != root;) {
      auto it = parent.find(at);
      at = it->second;
      it->second = root;
    }
    return root;
  };
  for (const auto& [iri, c] : classes) {
    for (const auto& e : c.equivalent) {
      const std::string a = find(iri), b = find(e);
      if (a == b) continue;
      parent[std::max(a, b)] = std::min(a, b);
      parent.try_emplace(std::min(a, b), std::min(a, b));
    }
  }
  canonical_.clear();
  members_.clear();
  domain_cache_.clear();
  range_cache_.clear();
  restriction_cache_.clear();
  for (const auto& [iri, c] : classes) {
    const std::string root = find(iri);
    if (root == iri) continue;
    canonical_[iri] = root;
    members_[root].push_back(iri);
  }
  ancestors_.clear();
}

const std::set<std::string>& OntologyModel::ancestors(const std::string& iri) const {
  const std::string& self = canonical(iri);
  if (auto it = ancestors_.find(self); it != ancestors_.end()) return it->second;
  // Iterative DFS over the merged groups; the builder has rejected cycles, but a model built by hand may
  // have one, so visited marks keep this finite.
  std::set<std::string> out;
  std::vector<std::string> stack{self};
  while (!stack.empty()) {
    const std::string cur = stack.back();
    stack.pop_back();
    if (!out.insert(cur).second) continue;
    if (auto m = members_.find(cur); m != members_.end())
      for (const auto& member : m->second)
        if (auto c = classes.find(member); c != classes.end())
          for (const auto& p : c->second.parents) stack.push_back(canonical(p));
    if (auto c = classes.find(cur); c != classes.end())
      for (const auto& p : c->second.parents) stack.push_back(canonical(p));
  }
  return ancestors_.emplace(self, std::move(out)).first->second;
}

bool OntologyModel::is_subclass(const std::string& sub, const std::string& super) const {
  if (super == "http://www.w3.org/2002/07/owl#Thing") return true;
  return ancestors(sub).count(canonical(super)) != 0;
}

bool OntologyModel::is_subproperty(const std::string& sub, const std::string& super) const {
  std::set<std::string> seen;
  std::vector<std::string> stack{sub};
  while (!stack.empty()) {
    const std::string cur = stack.back();
    stack.pop_back();
    if (cur == super) return true;
    if (!seen.insert(cur).second) continue;
    if (auto p = properties.find(cur); p != properties.end())
      for (const auto& s : p->second.supers) stack.push_back(s);
  }
  return false;
}

namespace {
std::vector<std::string> super_properties_closure(const OntologyModel& m, const std::string& p) {
  std::vector<std::string> order;
  std::set<std::string> seen;
  std::vector<std::string> stack{p};
  while (!stack.empty()) {
    const std::string cur = stack.back();
    stack.pop_back();
    if (!seen.insert(cur).second) continue;
    order.push_back(cur);
    if (auto it = m.properties.find(cur); it != m.properties.end())
      for (auto s = it->second.supers.rbegin(); s != it->second.supers.rend(); ++s) stack.push_back(*s);
  }
  return order;  // p first, then its ancestors depth-first
}
}  // namespace

namespace {
/// The axioms of a property and its super-properties (`field` is &PropertyInfo::domain or ::range).
TypeConstraint inherited_axioms(const OntologyModel& m, const std::string& property,
                                TypeConstraint PropertyInfo::*field) {
  TypeConstraint all;
  for (const auto& p : super_properties_closure(m, property))
    if (auto it = m.properties.find(p); it != m.properties.end())
      for (const auto& axiom : it->second.*field)
        if (std::find(all.begin(), all.end(), axiom) == all.end()) all.push_back(axiom);
  return all;
}

/// Drops an axiom another one implies: {A} implies {B} when A ⊑ B, and implies a union with a member B ⊒ A.
TypeConstraint without_implied(const OntologyModel& m, const TypeConstraint& all) {
  TypeConstraint kept;
  for (std::size_t i = 0; i < all.size(); ++i) {
    bool implied = false;
    for (std::size_t j = 0; j < all.size() && !implied; ++j) {
      if (i == j || all[j].size() != 1) continue;
      const bool covers =
          std::any_of(all[i].begin(), all[i].end(), [&](const std::string& b) { return m.is_subclass(all[j][0], b); });
      const bool equivalent = all[i].size() == 1 && m.is_subclass(all[i][0], all[j][0]);
      implied = covers && !(equivalent && i < j);  // of two equivalent axioms, keep the first
    }
    if (!implied) kept.push_back(all[i]);
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}
}  // namespace

TypeConstraint OntologyModel::effective_domain(const std::string& property) const {
  if (auto c = domain_cache_.find(property); c != domain_cache_.end()) return c->second;
  return domain_cache_[property] = without_implied(*this, inherited_axioms(*this, property, &PropertyInfo::domain));
}

TypeConstraint OntologyModel::effective_range(const std::string& property) const {
  if (auto c = range_cache_.find(property); c != range_cache_.end()) return c->second;
  return range_cache_[property] = effective_range_uncached(property);
}

TypeConstraint OntologyModel::effective_range_uncached(const std::string& property) const {
  auto it = properties.find(property);
  if (it == properties.end()) return {};
  if (it->second.kind == PropertyKind::data) {
    for (const auto& p : super_properties_closure(*this, property))
      if (auto q = properties.find(p); q != properties.end() && !q->second.range.empty()) return q->second.range;
    return {};
  }
  return without_implied(*this, inherited_axioms(*this, property, &PropertyInfo::range));
}

TypeConstraint OntologyModel::value_restriction(const std::string& subject_class, const std::string& property) const {
  // Asked once per scene relation at launch: computed once per (class, property).
  const auto key = std::pair{subject_class, property};
  if (auto c = restriction_cache_.find(key); c != restriction_cache_.end()) return c->second;
  TypeConstraint out;
  const std::vector<std::string> supers = super_properties_closure(*this, property);
  auto add_from = [&](const std::string& cls) {
    auto c = classes.find(cls);
    if (c == classes.end()) return;
    for (const auto& q : supers)
      if (auto r = c->second.value_restrictions.find(q); r != c->second.value_restrictions.end())
        for (const auto& axiom : r->second)
          if (std::find(out.begin(), out.end(), axiom) == out.end()) out.push_back(axiom);
  };
  // ancestors() are canonical IRIs; a restriction may sit on any member of an equivalence group.
  for (const auto& a : ancestors(subject_class)) {
    add_from(a);
    if (auto m = members_.find(a); m != members_.end())
      for (const auto& member : m->second) add_from(member);
  }
  return restriction_cache_[key] = without_implied(*this, out);
}

bool OntologyModel::relates_classes(const std::string& subject_class, const std::string& property,
                                    const std::string& object_class) const {
  auto related = [&](const std::string& a, const std::string& b) { return is_subclass(a, b) || is_subclass(b, a); };
  for (const auto& [iri, info] : classes) {
    if (info.class_relations.empty() || !related(iri, subject_class)) continue;
    for (const auto& [p, fillers] : info.class_relations) {
      if (!is_subproperty(p, property)) continue;
      for (const auto& f : fillers)
        if (related(f, object_class)) return true;
    }
  }
  return false;
}

std::string OntologyModel::typing(const std::string& iri, bool curies) const {
  auto name = [&](const std::string& x) { return curies ? curie(x) : x; };
  auto constraint = [&](const TypeConstraint& tc) {
    if (tc.empty()) return std::string("-");
    std::string out;
    for (const auto& axiom : tc) {
      if (!out.empty()) out += " and ";
      std::string u;
      for (const auto& c : axiom) u += (u.empty() ? "" : " or ") + name(c);
      out += u;
    }
    return out;
  };
  if (auto c = classes.find(iri); c != classes.end()) {
    std::set<std::string> parents;
    for (const auto& p : c->second.parents) parents.insert(name(canonical(p)));
    std::string out = "class; parents:";
    for (const auto& p : parents) out += " " + p;
    if (parents.empty()) out += " -";
    for (const auto& [p, tc] : c->second.value_restrictions) out += "; " + name(p) + " only " + constraint(tc);
    return out;
  }
  if (auto p = properties.find(iri); p != properties.end()) {
    std::string out = p->second.kind == PropertyKind::object ? "object property" : "data property";
    if (p->second.functional) out += ", functional";
    out += "; super:";
    for (const auto& s : p->second.supers) out += " " + name(s);
    if (p->second.supers.empty()) out += " -";
    out += "; domain: " + constraint(effective_domain(iri)) + "; range: " + constraint(effective_range(iri));
    return out;
  }
  return {};
}

bool OntologyModel::disjoint(const std::string& a, const std::string& b) const {
  const auto& aa = ancestors(a);
  const auto& bb = ancestors(b);
  for (const auto& x : aa) {
    auto c = classes.find(x);
    if (c == classes.end()) continue;
    for (const auto& d : c->second.disjoint)
      if (bb.count(canonical(d)) != 0) return true;
  }
  for (const auto& x : bb) {
    auto c = classes.find(x);
    if (c == classes.end()) continue;
    for (const auto& d : c->second.disjoint)
      if (aa.count(canonical(d)) != 0) return true;
  }
  return false;
}

std::string OntologyModel::curie(const std::string& iri) const {
  auto [ns, local] = split_iri(iri);
  if (auto it = prefixes.find(ns); it != prefixes.end()) return it->second + ":" + local;
  static const std::map<std::string, std::string> standard = {
      {vocab::rdf, "rdf"}, {vocab::rdfs, "rdfs"}, {vocab::owl, "owl"}, {vocab::xsd, "xsd"}};
  if (auto it = standard.find(ns); it != standard.end()) return it->second + ":" + local;
  return "<" + iri + ">";
}

std::optional<std::string> OntologyModel::expand(const std::string& curie) const {
  const auto colon = curie.find(':');
  if (colon == std::string::npos) return std::nullopt;
  const std::string prefix = curie.substr(0, colon);
  for (const auto& [ns, p] : prefixes)
    if (p == prefix) return ns + curie.substr(colon + 1);
  return std::nullopt;
}

namespace {
// FNV-1a, 64 bit: stable across platforms and runs, cheap, and enough to detect drift (not a security hash).
struct Fnv {
  std::uint64_t h = 14695981039346656037ull;
  void add(const std::string& s) {
    for (unsigned char c : s) {
      h ^= c;
      h *= 1099511628211ull;
    }
    h ^= 0xff;  // separator, so that ("ab","c") and ("a","bc") differ
    h *= 1099511628211ull;
  }
};
}  // namespace

std::uint64_t OntologyModel::fingerprint() const {
  Fnv f;
  for (const auto& [iri, c] : classes) {
    f.add("C");
    f.add(iri);
    f.add(canonical(iri));
    for (const auto& p : c.parents) f.add(p);
    f.add("|");
    for (const auto& d : c.disjoint) f.add(d);
    for (const auto& [p, tc] : c.value_restrictions) {
      f.add("R");
      f.add(p);
      for (const auto& axiom : tc) {
        f.add("(");
        for (const auto& x : axiom) f.add(x);
      }
    }
  }
  for (const auto& [iri, p] : properties) {
    f.add(p.kind == PropertyKind::object ? "O" : "D");
    f.add(iri);
    f.add(p.functional ? "F" : "-");
    for (const auto& s : p.supers) f.add(s);
    for (const auto* tc : {&p.domain, &p.range}) {
      f.add("|");
      for (const auto& axiom : *tc) {
        f.add("(");
        for (const auto& x : axiom) f.add(x);
      }
    }
    f.add("|");
    for (const auto& i : p.inverse) f.add(i);
  }
  return f.h;
}

}  // namespace ezs::ontology
