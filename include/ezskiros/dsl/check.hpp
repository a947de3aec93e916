// Compile-time whole-description checks: EZS_SKILL_CHECK(Pick) (or the launcher's skill list) runs the rules of
// description_rules.hpp on the skill's description, consteval. A violation calls the blamed parameter's
// report_* member, which calls a non-constexpr diagnostic: the compilation fails naming the skill, the
// parameter and the rule.
#pragma once

#include <ezskiros/dsl/description_rules.hpp>
#include <ezskiros/dsl/skill_base.hpp>
#include <ezskiros/dsl/tree_rules.hpp>

namespace ezs {

namespace detail {

/// The rules' view of a live skill object.
constexpr description_view view_of(const skill_base& s) {
  return {s.param_records(),
          s.param_count(),
          {s.pre.begin(), s.hold.begin(), s.post.begin()},
          {s.pre.size(), s.hold.size(), s.post.size()}};
}

/// The compile-time reporter: blames the parameter, which stops the compilation.
struct compile_time_reporter {
  const skill_base& skill;
  const description_view& view;

  constexpr void duplicate_name(int p, int /*first*/) {
    skill.param(static_cast<std::size_t>(p)).report_duplicate_name();
  }
  constexpr void unlinked_inferred(int p) {
    skill.param(static_cast<std::size_t>(p)).report_unlinked_inferred_parameter();
  }
  constexpr void contradiction(condition_set_id set, int /*first*/, int second) {
    const condition_record& c = at(set, second);
    skill.param(static_cast<std::size_t>(c.subject)).report_contradiction(c);
  }
  constexpr void functional_conflict(condition_set_id set, int /*first*/, int second) {
    const condition_record& c = at(set, second);
    skill.param(static_cast<std::size_t>(c.subject)).report_functional_conflict(c);
  }
  constexpr void generated_not_optional(int i) {
    skill.param(static_cast<std::size_t>(at(condition_set_id::post, i).subject)).report_generated_not_optional();
  }
  [[nodiscard]] constexpr const condition_record& at(condition_set_id set, int i) const {
    return view.sets[static_cast<int>(set)][i];
  }
};

/// The compile-time reporter of tree rules: blames the child's parameter, through the child's skill_info.
struct tree_compile_time_reporter {
  const tree_view& tree;

  constexpr void blame(int node, int child_param, blame_kind kind) { tree.nodes[node].skill->blame(child_param, kind); }
  constexpr void unknown_child_param(int, int) {}  // rejected where it is written (child_checks.hpp)
  constexpr void unset_key(int node, int, int) {
    tree.nodes[node].skill->blame(static_cast<int>(tree.nodes[node].at.line), {});  // the unset's line
  }
  // One member per row of EZS_TREE_DIAGNOSTICS: the rule's details (the launch message's) are not needed here.
#define EZS_TREE_REPORT_(kind, member, function)     \
  template <class... Details>                        \
  constexpr void kind(int node, int p, Details...) { \
    blame(node, p, blame_kind::kind);                \
  }
  EZS_TREE_DIAGNOSTICS(EZS_TREE_REPORT_)
#undef EZS_TREE_REPORT_
};

}  // namespace detail

/// Runs every whole-description rule on S at compile time; true when S is clean.
template <skill_description S>
consteval bool check_description() {
#ifndef EZS_NO_CHECKS
  S skill;  // named `skill`: clang prints the blamed parameter as '&skill.GraspPose'
  skill.description();
  const description_view view = detail::view_of(skill);
  detail::compile_time_reporter report{skill, view};
  rules::all(view, report);
  if constexpr (static_compound<S>) {
    const auto t = skill.expand();
    const tree_view tv = view_of(t);
    detail::tree_compile_time_reporter tree_report{tv};
    rules::tree(view, tv, tree_report);
  }
#endif
  return true;
}

}  // namespace ezs

/// Checks a skill description at compile time (whole-description rules; type-level rules always apply).
#define EZS_SKILL_CHECK(S) static_assert(::ezs::check_description<S>(), "ezskiros: " #S " has a description error")

namespace ezs {
namespace detail {
template <class... S>
consteval bool names_unique() {
  constexpr std::string_view names[] = {std::string_view(S::name)...};
  bool clash = false;
  for (std::size_t i = 0; i < sizeof...(S); ++i)
    for (std::size_t j = 0; j < i; ++j) clash = clash || names[i] == names[j];
  return !clash;
}
}  // namespace detail

/// Checks several skills at once (the launcher's skill list does this): true when all are clean, and no two
/// share a name.
template <skill_description... S>
consteval bool check_descriptions() {
  if constexpr (sizeof...(S) > 1) {
    if (!detail::names_unique<S...>()) diagnostic::two_skills_share_a_name__see_troubleshooting_md_duplicate_skill();
  }
  return (check_description<S>() && ...);
}
}  // namespace ezs
