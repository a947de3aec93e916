// The tree rules' reporter where a world model is loaded: it reports as tree_reporter does, and tells the sibling
// rule which of a tree's terms name one element (rules::parent_terms), by IRI, so that a CURIE and the IRI it
// stands for are one element: the parent's parameters with one value (a task's), and the element ids the tree is
// given (a task's arguments, configured values).
#pragma once

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <ezskiros/dsl/tree_report.hpp>

#include "ezskiros/runtime/world_model.hpp"

namespace ezs::runtime {

class ElementTreeReporter : public tree_reporter {
 public:
  /// `param_iris`: for each of the parent's first parameters, the IRI of the element it is (a task parameter's
  /// value), empty where there is none. A compound skill's parameters have no value until it runs: none.
  ElementTreeReporter(std::string_view parent_name, const description_view& parent, const tree_view& t,
                      std::string_view parent_kind, const std::vector<std::string>& param_iris,
                      const WorldModel& world);

  /// The element `term` names: the first parent parameter with its value; for an element id written as a
  /// binding, that parameter if there is one, else an id of its own past the parent's parameters (the sibling
  /// rule only compares these); else `term`.
  [[nodiscard]] int element_term(int node, int param, int term);

 private:
  const WorldModel& world_;
  std::unordered_map<std::string, int> by_iri_;  // an element's IRI -> its id
  std::vector<int> same_as_;                     // parent parameter -> the first with the same value
  int next_id_;
};

/// Every tree rule on a compound skill's tree, as check_tree runs them, with the element ids the tree is given
/// (`c.get<skiros::Location>("place")`) compared as IRIs in `world`.
std::vector<description_problem> check_tree_in(const skill_info& parent, const tree_view& t, const WorldModel& world);

}  // namespace ezs::runtime
