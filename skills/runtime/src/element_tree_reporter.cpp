#include "ezskiros/runtime/element_tree_reporter.hpp"

namespace ezs::runtime {

ElementTreeReporter::ElementTreeReporter(std::string_view parent_name, const description_view& parent,
                                         const tree_view& t, std::string_view parent_kind,
                                         const std::vector<std::string>& param_iris, const WorldModel& world)
    : tree_reporter(parent_name, parent, t, parent_kind),
      world_(world),
      next_id_(static_cast<int>(parent.param_count)) {
  for (std::size_t i = 0; i < parent.param_count; ++i) {
    const bool has_value = i < param_iris.size() && !param_iris[i].empty();
    same_as_.push_back(has_value ? by_iri_.try_emplace(param_iris[i], static_cast<int>(i)).first->second
                                 : static_cast<int>(i));
  }
}

int ElementTreeReporter::element_term(int node, int param, int term) {
  if (term >= 0) return same_as_[static_cast<std::size_t>(term)];  // a parent parameter: one entry each
  if (term != rules::kConstant) return term;
  const binding_record* b = rules::binding_for(tree(), tree().nodes[node], param);
  if (b == nullptr || b->kind != binding_kind::specify_element) return term;
  std::string iri = world_.expand(std::string(b->element));
  if (iri.empty()) return term;  // an unknown prefix: reported by the checks of the values
  const auto [found, added] = by_iri_.try_emplace(std::move(iri), next_id_);
  if (added) ++next_id_;
  return found->second;
}

std::vector<description_problem> check_tree_in(const skill_info& parent, const tree_view& t, const WorldModel& world) {
  const description_view view = parent.view();
  ElementTreeReporter report(parent.name, view, t, "skill", {}, world);
  rules::tree(view, t, report);
  return report.problems();
}

}  // namespace ezs::runtime
