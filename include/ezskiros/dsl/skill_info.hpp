// A skill type's description as a constant: the one skill record. What a parent's compile-time checks know
// about a child, what the launch checks trace, and what the executor knows about a skill. One per skill
// type, built by the same constexpr description() the compiler checks.
#pragma once

#include <cstddef>
#include <string_view>

#include <ezskiros/dsl/description_rules.hpp>
#include <ezskiros/dsl/skill_base.hpp>

namespace ezs {

/// Which compile-time diagnostic to raise against a child's parameter (tree rules).
#define EZS_BLAME_KIND_(kind, member, function) kind,
enum class blame_kind : std::uint8_t { EZS_TREE_DIAGNOSTICS(EZS_BLAME_KIND_) };
#undef EZS_BLAME_KIND_

/// A read-only run of records (std::span without its header's compile cost).
template <class T>
struct record_span {
  const T* items = nullptr;
  std::size_t count = 0;
  [[nodiscard]] constexpr std::size_t size() const { return count; }
  [[nodiscard]] constexpr const T& operator[](std::size_t i) const { return items[i]; }
  [[nodiscard]] constexpr const T* begin() const { return items; }
  [[nodiscard]] constexpr const T* end() const { return items + count; }
};

struct skill_info {
  std::string_view name;
  std::size_t param_count = 0;
  param_record params[skill_base::max_params]{};
  std::size_t set_sizes[3]{};
  condition_record sets[3][condition_set::capacity]{};
  std::size_t term_relation_count = 0;
  term_relation_record term_relations[skill_base::max_term_relations]{};
  /// Raises the diagnostic `kind` against parameter `param` of this skill type (compile time only: it calls
  /// a non-constexpr function through the parameter, which names it).
  void (*blame)(int param, blame_kind kind) = nullptr;

  /// The parameter called `n`, or -1.
  [[nodiscard]] constexpr int param_index(std::string_view n) const {
    for (std::size_t i = 0; i < param_count; ++i)
      if (params[i].name == n) return static_cast<int>(i);
    return -1;
  }
  [[nodiscard]] constexpr record_span<param_record> parameters() const { return {params, param_count}; }
  [[nodiscard]] constexpr record_span<condition_record> set(condition_set_id id) const {
    const auto k = static_cast<std::size_t>(id);
    return {sets[k], set_sizes[k]};
  }
  /// The view the rules of description_rules.hpp run on.
  [[nodiscard]] constexpr description_view view() const {
    return {params, param_count, {sets[0], sets[1], sets[2]}, {set_sizes[0], set_sizes[1], set_sizes[2]}};
  }
};

namespace detail {
template <class S>
constexpr void blame_child_param(int param, blame_kind kind) {
  S child;  // named `child`: clang prints '&child.Gripper->report_...()'
  if (param < 0 || static_cast<std::size_t>(param) >= child.param_count()) return;  // a skill may have none
  const param_base& p = child.param(static_cast<std::size_t>(param));
  switch (kind) {
#define EZS_BLAME_CASE_(kind, member, function) \
  case blame_kind::kind:                        \
    p.member();                                 \
    break;
    EZS_TREE_DIAGNOSTICS(EZS_BLAME_CASE_)
#undef EZS_BLAME_CASE_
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
  info.term_relation_count = skill.term_relation_count();
  for (std::size_t i = 0; i < skill.term_relation_count(); ++i) info.term_relations[i] = skill.term_relations()[i];
  info.blame = &blame_child_param<S>;
  return info;
}
}  // namespace detail

/// The constant description of skill type S.
template <class S>
inline constexpr skill_info skill_info_v = detail::make_skill_info<S>();

}  // namespace ezs
