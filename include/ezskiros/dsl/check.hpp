// Compile-time whole-description checks: EZS_SKILL_CHECK(Pick) (or the launcher's skill list) runs the rules of
// description_rules.hpp on the skill's record, consteval, and reads what the tree rules found in its tree. A
// violation calls the blamed parameter's report_* member, or a tree diagnostic (tree_diagnostics.hpp), which
// calls a non-constexpr function: the compilation fails naming the skill, the parameter and the rule.
#pragma once

#include <ezskiros/dsl/description_rules.hpp>
#include <ezskiros/dsl/skill_base.hpp>
#include <ezskiros/dsl/tree_diagnostics.hpp>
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

/// The first finding of the whole-description rules on a skill's record. The check runs them on skill_info_v,
/// which is built anyway for every skill a tree or a registry names, so a clean skill costs no skill object of
/// its own; a finding is then blamed on a live one (blame_description).
struct description_finding {
  enum class rule : std::uint8_t {
    none,
    duplicate_name,
    unlinked_inferred,
    contradiction,
    functional_conflict,
    generated_not_optional
  };
  rule found = rule::none;
  int param = -1;
  condition_set_id set = condition_set_id::pre;
  int condition = -1;

  constexpr void duplicate_name(int p, int /*first*/) { first(rule::duplicate_name, p, {}, -1); }
  constexpr void unlinked_inferred(int p) { first(rule::unlinked_inferred, p, {}, -1); }
  constexpr void contradiction(condition_set_id s, int /*first*/, int second) {
    first(rule::contradiction, -1, s, second);
  }
  constexpr void functional_conflict(condition_set_id s, int /*first*/, int second) {
    first(rule::functional_conflict, -1, s, second);
  }
  constexpr void generated_not_optional(int i) { first(rule::generated_not_optional, -1, condition_set_id::post, i); }

 private:
  constexpr void first(rule r, int p, condition_set_id s, int c) {
    if (found != rule::none) return;
    found = r;
    param = p;
    set = s;
    condition = c;
  }
};

/// Blames a description finding on the parameter it is about, through a live skill object: the parameter's
/// report_* member calls a non-constexpr function, which stops the compilation naming it.
template <class S>
constexpr void blame_description(const description_finding& f) {
  S skill;  // named `skill`: clang prints the blamed parameter as '&skill.GraspPose'
  skill.description();
  using rule = description_finding::rule;
  const condition_set* sets[3] = {&skill.pre, &skill.hold, &skill.post};
  const auto param = [&](int p) -> const param_base& { return skill.param(static_cast<std::size_t>(p)); };
  const auto condition = [&]() -> const condition_record& {
    return (*sets[static_cast<int>(f.set)])[static_cast<std::size_t>(f.condition)];
  };
  switch (f.found) {
    case rule::none:
      break;
    case rule::duplicate_name:
      param(f.param).report_duplicate_name();
      break;
    case rule::unlinked_inferred:
      param(f.param).report_unlinked_inferred_parameter();
      break;
    case rule::contradiction:
      param(condition().subject).report_contradiction(condition());
      break;
    case rule::functional_conflict:
      param(condition().subject).report_functional_conflict(condition());
      break;
    case rule::generated_not_optional:
      param(condition().subject).report_generated_not_optional();
      break;
  }
}

/// The tree rules' first finding, with what its diagnostic names (tree_problem).
struct tree_problem_recorder {
  const description_view& parent;
  const tree_view& tree;
  tree_problem found{};

  constexpr void unknown_child_param(int, int) {}  // rejected where it is written (child_checks.hpp)
  constexpr void bound_twice(int node, int p) { first(tree_rule::bound_twice, node, p); }
  constexpr void remap_clash(int node, int p) {
    first(tree_rule::remap_clash, node, p, rules::parent_of(parent, tree, tree.nodes[node], p));
  }
  constexpr void unprovided(int node, int p) {
    first(tree_rule::unprovided, node, p, similar_param(parent, tree.nodes[node].skill->params[p].name));
  }
  constexpr void incompatible(int node, int p, int parent_param) {
    first(tree_rule::incompatible, node, p, parent_param);
  }
  constexpr void sibling_contradiction(int node, int p, int earlier, int pre, int /*post*/) {
    if (first(tree_rule::sibling_contradiction, node, p, -1, tree.nodes[earlier].skill)) found.condition = pre;
  }
  constexpr void unset_key(int node, int closest_node, int closest_param) {
    first(tree_rule::unset_key, node, -1, -1, closest_node >= 0 ? tree.nodes[closest_node].skill : nullptr,
          closest_param);
  }
  constexpr void retry_count(int node) {
    if (first(tree_rule::retry_count, node, -1)) found.retries = tree.nodes[node].retries;
  }
  constexpr void latch(int node) { first(tree_rule::latch, node, -1); }

 private:
  /// Keeps the finding if it is the first; true if it was.
  constexpr bool first(tree_rule r, int node, int p, int parent_param = -1, const skill_info* other = nullptr,
                       int other_param = -1) {
    if (found.rule != tree_rule::none) return false;
    const node_record& n = tree.nodes[node];
    // By kind, not by a null test of `skill`: g++ under ASan cannot fold that (see same_entity).
    const bool has_record = n.kind == node_kind::skill || n.kind == node_kind::unset;
    found = {r, has_record ? n.skill : nullptr, p, n.at.line, parent_param, other, other_param};
    return true;
  }
};

template <class S>
constexpr tree_problem first_tree_problem(const S& skill, const skill_info& info) {
  if constexpr (static_compound<S>) {
    const auto t = skill.expand();
    const tree_view tv = view_of(t);
    const description_view parent = info.view();
    tree_problem_recorder found{parent, tv};
    rules::check_structure(tv, found);
    rules::tree(parent, tv, found);
    return found.found;
  } else {
    return {};
  }
}

}  // namespace detail

/// Runs every whole-description rule and every tree rule on S at compile time; true when S is clean. The rules
/// run on S's record (skill_info_v), where the tree rules ran already; a finding stops the compilation with its
/// diagnostic.
template <skill_description S>
consteval bool check_description() {
#ifndef EZS_NO_CHECKS
  detail::description_finding found;
  rules::all(skill_info_v<S>.view(), found);
  if (found.found != detail::description_finding::rule::none) detail::blame_description<S>(found);
  if constexpr (skill_info_v<S>.tree.rule != tree_rule::none) detail::report_tree_problem<S, skill_info_v<S>.tree>();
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
