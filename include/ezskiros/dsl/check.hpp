// Compile-time whole-description checks: EZS_SKILL_CHECK(Pick) (or the launcher's skill list) runs the rules of
// description_rules.hpp on the skill's record, consteval, and reads what the tree rules found in its tree. A
// violation calls the blamed parameter's report_* member, or a tree diagnostic (tree_diagnostics.hpp), which
// calls a non-constexpr function: the compilation fails naming the skill, the parameter and the rule.
#pragma once

#include <type_traits>

#include <ezskiros/dsl/description_rules.hpp>
#include <ezskiros/dsl/param_tag.hpp>
#include <ezskiros/dsl/skill_base.hpp>
#include <ezskiros/dsl/tree_diagnostics.hpp>
#include <ezskiros/dsl/tree_rules.hpp>

namespace ezs {

static_assert(skill_base::max_params <= rules::max_compared && condition_set::capacity <= rules::max_compared,
              "the description rules would not look at every parameter or condition of a skill");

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

/// The whole-description rules' first finding on a skill record.
constexpr description_finding first_description_finding(const skill_info& info) {
  description_finding found;
  rules::all(info.view(), found);
  return found;
}

template <class S>
inline constexpr description_finding description_finding_v = first_description_finding(skill_info_v<S>);

/// A parameter's name as a complete object, which a template argument may name (clang 14 refuses a subobject).
template <class S, int P>
struct param_name {
  static constexpr std::string_view value = skill_info_v<S>.params[P].name;
};

/// Blames a finding on a parameter when its declared type cannot be found (param_tag.hpp: two parameters of one
/// skill and the skill it extends declared on the same line of files whose names have the same length): the
/// diagnostic names the rule and the parameter (g++: the template argument; clang: report's last argument).
template <const fixed_string Name>
struct untagged_param {
  static constexpr void report_unlinked_inferred_parameter() {
    diagnostic::
        inferred_parameter_is_not_linked_to_a_required_or_optional_one__see_troubleshooting_md_unlinked_inferred();
  }
  static constexpr void report_contradiction(const condition_record&) {
    diagnostic::condition_is_both_asserted_and_negated__see_troubleshooting_md_contradiction();
  }
  static constexpr void report_functional_conflict(const condition_record&) {
    diagnostic::functional_property_has_two_values_for_one_subject__see_troubleshooting_md_functional_conflict();
  }
  static constexpr void report_duplicate_name() {
    diagnostic::parameter_name_declared_twice__see_troubleshooting_md_duplicate_parameter();
  }
  static constexpr void report_generated_not_optional() {
    diagnostic::generated_parameter_must_be_optional__see_troubleshooting_md_generate_not_optional();
  }
};

/// Calls the report_* member of `param` for finding F (`condition`: the condition it is about, if any). The
/// parameter's name is an argument for clang, which prints it ('report(..., &"Where"[0])').
template <description_finding F, class Param>
constexpr void report(const Param& param, const condition_record* condition, const char* /*parameter*/) {
  using rule = description_finding::rule;
  if constexpr (F.found == rule::duplicate_name)
    param.report_duplicate_name();
  else if constexpr (F.found == rule::unlinked_inferred)
    param.report_unlinked_inferred_parameter();
  else if constexpr (F.found == rule::contradiction)
    param.report_contradiction(*condition);
  else if constexpr (F.found == rule::functional_conflict)
    param.report_functional_conflict(*condition);
  else if constexpr (F.found == rule::generated_not_optional)
    param.report_generated_not_optional();
}

/// Blames description finding F of S on the parameter it is about, through a live skill object: the report_*
/// member of the parameter's declared type calls a non-constexpr function, which stops the compilation naming
/// the parameter. Instantiated only for a skill with a finding.
template <class S, description_finding F>
constexpr void blame_description() {
  constexpr bool about_condition = F.condition >= 0;
  constexpr int p = about_condition ? skill_info_v<S>.sets[static_cast<int>(F.set)][F.condition].subject : F.param;
  using tag = typename param_tag<S, p>::type;
  using name = param_name<S, p>;
  S skill;  // named `skill`: clang prints the blamed parameter as '&skill.GraspPose'
  skill.description();
  const condition_set* sets[3] = {&skill.pre, &skill.hold, &skill.post};
  const condition_record* condition =
      about_condition ? &(*sets[static_cast<int>(F.set)])[static_cast<std::size_t>(F.condition)] : nullptr;
  if constexpr (std::is_same_v<tag, none>)
    report<F>(untagged_param<text_v<name::value>>{}, condition, name::value.data());
  else
    report<F>(static_cast<const typename tag::ezs_declared&>(skill.param(static_cast<std::size_t>(p))), condition,
              name::value.data());
}

/// The tree rules' first finding, with what its diagnostic names (tree_problem).
struct tree_problem_recorder {
  const description_view& parent;
  const tree_view& tree;
  tree_problem found{};

  // Rejected where they are written, by child<>'s constraints (child_checks.hpp): a tree built from child<>
  // calls has none of these, so the rules skip the last two (rules::check_child_bindings).
  static constexpr bool bindings_refused_where_written = true;
  constexpr void unknown_child_param(int, int) {}
  constexpr void bound_twice(int, int) {}
  constexpr void remap_clash(int, int) {}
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
  if constexpr (constexpr auto& found = detail::description_finding_v<S>;
                found.found != detail::description_finding::rule::none)
    detail::blame_description<S, found>();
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
    for (std::size_t j = 0; j < i; ++j) clash = clash || same_text(names[i], names[j]);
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
