#include "ezskiros/runtime/class_lattice.hpp"

#include <set>

#include "ezskiros/ontology/limits.hpp"

namespace ezs::runtime {

ClassLattice::ClassLattice(const ontology::OntologyModel& model) {
  std::map<std::string, class_node*> mutable_nodes;
  for (const auto& [iri, c] : model.classes) {
    const std::string& iri_s = strings_.emplace_back(iri);
    const std::string& curie = strings_.emplace_back(model.curie(iri));
    class_node& n = nodes_.emplace_back();
    n.iri = iri_s;
    n.curie = curie;
    mutable_nodes[iri] = &n;
    by_iri_[iri] = &n;
  }
  for (const auto& [iri, c] : model.classes) {
    auto& parents = parents_.emplace_back();
    // Parents only: equivalences would make cycles, which ezs::is_subclass does not expect (the ontology
    // builder has rejected subClassOf cycles).
    for (const auto& p : c.parents)
      if (auto it = by_iri_.find(p); it != by_iri_.end() && p != iri) parents.push_back(it->second);
    mutable_nodes[iri]->parents = parents.data();
    mutable_nodes[iri]->parent_count = parents.size();
    // Its own IRI first, then its ancestors', as the generated header lists them, up to the header's limit: past
    // it, classes that meet only below the rest are taken as disjoint (the check refuses more, never less).
    if (const auto& above = model.ancestors(iri);
        parents.size() > 1 && join_ancestor_count_ + above.size() <= ontology::limits::join_ancestors) {
      auto& up = join_iris_.emplace_back(1, mutable_nodes[iri]->iri.data());
      for (const auto& a : above)
        if (auto it = by_iri_.find(a); it != by_iri_.end() && it->second != mutable_nodes[iri])
          up.push_back(it->second->iri.data());
      join_ancestor_count_ += above.size();
      joins_.push_back({up.data(), up.size()});
    }
  }
  all_joins_ = {joins_.data(), joins_.size()};
  for (class_node& n : nodes_) n.joins = &all_joins_;
}

const class_node* ClassLattice::find(const std::string& iri) const {
  auto it = by_iri_.find(iri);
  return it == by_iri_.end() ? nullptr : it->second;
}

}  // namespace ezs::runtime
