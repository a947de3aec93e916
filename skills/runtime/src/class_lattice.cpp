#include "ezskiros/runtime/class_lattice.hpp"

#include <set>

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
  }
}

const class_node* ClassLattice::find(const std::string& iri) const {
  auto it = by_iri_.find(iri);
  return it == by_iri_.end() ? nullptr : it->second;
}

}  // namespace ezs::runtime
