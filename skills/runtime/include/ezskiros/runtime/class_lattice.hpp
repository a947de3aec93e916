// The ontology loaded at launch as ezs::class_node objects, so that the rules written over records
// (tree_rules.hpp) reason with it exactly as they do with the compiled lattice.
#pragma once

#include <deque>
#include <map>
#include <string>
#include <vector>

#include <ezskiros/dsl/records.hpp>

#include "ezskiros/ontology/ontology_model.hpp"

namespace ezs::runtime {

class ClassLattice {
 public:
  explicit ClassLattice(const ontology::OntologyModel& model);
  // Its nodes point at its members (class_node::joins at all_joins_).
  ClassLattice(const ClassLattice&) = delete;
  ClassLattice& operator=(const ClassLattice&) = delete;
  /// The node of a class IRI (nullptr if the ontology has no such class).
  [[nodiscard]] const class_node* find(const std::string& iri) const;

 private:
  std::deque<std::string> strings_;
  std::deque<class_node> nodes_;
  std::deque<std::vector<const class_node*>> parents_;
  std::deque<std::vector<const char*>> join_iris_;  // each join's class and its ancestors (class_join)
  std::vector<class_join> joins_;                   // the classes with several parents
  class_joins all_joins_{};                         // what class_node::joins points at
  std::size_t join_ancestor_count_ = 0;             // the IRIs in join_iris_ (limits::join_ancestors)
  std::map<std::string, const class_node*> by_iri_;
};

}  // namespace ezs::runtime
