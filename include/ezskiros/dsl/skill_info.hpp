// A skill type's description as a constant: what a parent's compile-time checks know about a child, and
// what the executor knows about a skill. One per skill type, built by the same constexpr description().
#pragma once

#include <cstddef>
#include <string_view>

#include <ezskiros/dsl/skill_base.hpp>

namespace ezs {

/// Which compile-time diagnostic to raise against a child's parameter (tree rules).
enum class blame_kind : std::uint8_t { bound_twice, remap_clash, unprovided, incompatible, sibling_contradiction };

struct skill_info {
  std::string_view name;
  std::size_t param_count = 0;
  param_record params[skill_base::max_params]{};
  std::size_t set_sizes[3]{};
  condition_record sets[3][condition_set::capacity]{};
  /// Raises the diagnostic `kind` against parameter `param` of this skill type (compile time only: it calls
  /// a non-constexpr function through the parameter, which names it).
  void (*blame)(int param, blame_kind kind) = nullptr;

  [[nodiscard]] constexpr int param_index(std::string_view n) const {
    for (std::size_t i = 0; i < param_count; ++i)
      if (params[i].name == n) return static_cast<int>(i);
    return -1;
  }
};

namespace detail {
template <class S>
constexpr void blame_child_param(int param, blame_kind kind) {
  S child;  // named `child`: clang prints '&child.Gripper->report_...()'
  const param_base& p = child.param(static_cast<std::size_t>(param));
  switch (kind) {
    case blame_kind::bound_twice: p.report_bound_twice(); break;
    case blame_kind::remap_clash: p.report_remap_onto_existing_name(); break;
    case blame_kind::unprovided: p.report_required_not_provided(); break;
    case blame_kind::incompatible: p.report_incompatible_with_parent(); break;
    case blame_kind::sibling_contradiction: p.report_pre_contradicts_earlier_post(); break;
  }
}

template <class S>
consteval skill_info make_skill_info() {
  S skill;
  skill.description();
  skill_info info;
  info.name = S::name;
  info.param_count = skill.param_count();
  for (std::size_t i = 0; i < skill.param_count(); ++i) info.params[i] = skill.param_records()[i];
  const condition_set* sets[3] = {&skill.pre, &skill.hold, &skill.post};
  for (int k = 0; k < 3; ++k) {
    info.set_sizes[k] = sets[k]->size();
    for (std::size_t i = 0; i < sets[k]->size(); ++i) info.sets[k][i] = (*sets[k])[i];
  }
  info.blame = &blame_child_param<S>;
  return info;
}
}  // namespace detail

/// The constant description of skill type S.
template <class S>
inline constexpr skill_info skill_info_v = detail::make_skill_info<S>();

}  // namespace ezs
