// The compile-time diagnostics of the tree rules. A compound skill's record keeps the first finding
// (skill_info::tree, found where the record is built); EZS_SKILL_CHECK passes it here as a template argument.
// Each diagnostic is a constexpr function that calls the non-constexpr one whose name is the message
// (diagnostics.hpp). It takes the names twice: as template arguments, which g++ prints
// (`[with Parent = ezs::fixed_string<5>{"tidy"}; Child = ...; Line = 17; ...]`), and as call arguments, which
// clang prints (`in call to 'unprovided(&"tidy"[0], &"wm_move_object"[0], &"Object"[0], 17, &"Item"[0])'`).
// The line is the `child<>` call's (an unset's, a retry_on_fail's).
#pragma once

#include <string_view>

#include <ezskiros/dsl/diagnostics.hpp>
#include <ezskiros/dsl/fixed_string.hpp>
#include <ezskiros/dsl/skill_info.hpp>

namespace ezs::diagnostic {

template <fixed_string Parent, fixed_string Child, fixed_string Parameter, unsigned Line, fixed_string DidYouMean>
constexpr void unprovided(const char* /*parent*/, const char* /*child*/, const char* /*parameter*/, unsigned /*line*/,
                          const char* /*did_you_mean*/) {
  required_child_parameter_is_not_provided__see_troubleshooting_md_unprovided_parameter();
}
template <fixed_string Parent, fixed_string Child, fixed_string Parameter, unsigned Line, fixed_string ChildClass,
          fixed_string ParentParameter, fixed_string ParentClass>
constexpr void incompatible(const char* /*parent*/, const char* /*child*/, const char* /*parameter*/, unsigned /*line*/,
                            const char* /*child_class*/, const char* /*parent_parameter*/,
                            const char* /*parent_class*/) {
  parent_and_child_parameter_classes_cannot_both_hold__see_troubleshooting_md_incompatible_classes();
}
template <fixed_string Parent, fixed_string Child, fixed_string Parameter, unsigned Line, fixed_string Property,
          fixed_string Object, fixed_string EarlierSibling>
constexpr void sibling_contradiction(const char* /*parent*/, const char* /*child*/, const char* /*parameter*/,
                                     unsigned /*line*/, const char* /*property*/, const char* /*object*/,
                                     const char* /*earlier_sibling*/) {
  pre_condition_contradicts_an_earlier_siblings_post_condition__see_troubleshooting_md_sibling_contradiction();
}
template <fixed_string Parent, fixed_string Key, unsigned Line, fixed_string DidYouMean, fixed_string OfChild>
constexpr void unset_key(const char* /*parent*/, const char* /*key*/, unsigned /*line*/, const char* /*did_you_mean*/,
                         const char* /*of_child*/) {
  unset_names_a_key_no_earlier_child_has__see_troubleshooting_md_unset_key();
}

template <fixed_string Parent, unsigned Line, int Retries>
constexpr void retry_count(const char* /*parent*/, unsigned /*line*/, int /*retries*/) {
  retry_count_is_outside_0_to_1000__see_troubleshooting_md_retry_count();
}
template <fixed_string Parent, fixed_string Child, unsigned Line>
constexpr void latch(const char* /*parent*/, const char* /*child*/, unsigned /*line*/) {
  latch_needs_a_skill_after_a_skill_in_a_sequence__see_troubleshooting_md_latch();
}

}  // namespace ezs::diagnostic

namespace ezs::detail {

/// The names a tree problem leads to, as constants (static members: template arguments may name them).
template <class S, tree_problem P>
struct tree_problem_names {
  static constexpr std::string_view parent = S::name;
  // Which pointers are set is told by the rule and the indices, never by a null test: g++ under ASan cannot fold
  // the address of an inline variable compared with null (see same_entity).
  static constexpr std::string_view child = P.rule != tree_rule::retry_count ? P.child->name : std::string_view{""};
  static constexpr std::string_view param = P.rule == tree_rule::unset_key ? P.child->params[0].name
                                            : P.param >= 0                 ? P.child->params[P.param].name
                                                                           : std::string_view{""};
  static constexpr std::string_view child_class =
      P.rule == tree_rule::incompatible ? P.child->params[P.param].cls->curie : std::string_view{""};
  static constexpr std::string_view parent_param =
      P.parent_param >= 0 ? skill_info_v<S>.params[P.parent_param].name : std::string_view{""};
  static constexpr std::string_view parent_class =
      P.rule == tree_rule::incompatible ? skill_info_v<S>.params[P.parent_param].cls->curie : std::string_view{""};
  static constexpr std::string_view other =
      P.rule == tree_rule::sibling_contradiction || (P.rule == tree_rule::unset_key && P.other_param >= 0)
          ? P.other->name
          : std::string_view{""};
  /// sibling_contradiction: the pre-condition's property and object parameter, where it has them.
  static constexpr bool has_property = P.condition >= 0 &&
                                       P.child->sets[0][P.condition].kind != condition_kind::on_type &&
                                       P.child->sets[0][P.condition].kind != condition_kind::is_specified &&
                                       P.child->sets[0][P.condition].kind != condition_kind::generate &&
                                       P.child->sets[0][P.condition].kind != condition_kind::any_of;
  static constexpr std::string_view property =
      has_property ? P.child->sets[0][P.condition].property->curie : std::string_view{""};
  static constexpr std::string_view object = P.condition >= 0 && P.child->sets[0][P.condition].object >= 0
                                                 ? P.child->params[P.child->sets[0][P.condition].object].name
                                                 : std::string_view{""};
  static constexpr std::string_view other_param =
      P.other_param >= 0 ? P.other->params[P.other_param].name : std::string_view{""};
};

/// `text_v<V>`: the text of the constant V as a template argument.
template <const std::string_view& V>
inline constexpr fixed_string<V.size() + 1> text_v{V};

/// Raises the diagnostic of tree problem P of compound skill S.
template <class S, tree_problem P>
constexpr void report_tree_problem() {
  using N = tree_problem_names<S, P>;
  constexpr auto& parent = text_v<N::parent>;
  constexpr auto& child = text_v<N::child>;
  constexpr auto& param = text_v<N::param>;
  if constexpr (P.rule == tree_rule::unprovided)
    diagnostic::unprovided<parent, child, param, P.line, text_v<N::parent_param>>(
        N::parent.data(), N::child.data(), N::param.data(), P.line, N::parent_param.data());
  else if constexpr (P.rule == tree_rule::incompatible)
    diagnostic::incompatible<parent, child, param, P.line, text_v<N::child_class>, text_v<N::parent_param>,
                             text_v<N::parent_class>>(N::parent.data(), N::child.data(), N::param.data(), P.line,
                                                      N::child_class.data(), N::parent_param.data(),
                                                      N::parent_class.data());
  else if constexpr (P.rule == tree_rule::sibling_contradiction)
    diagnostic::sibling_contradiction<parent, child, param, P.line, text_v<N::property>, text_v<N::object>,
                                      text_v<N::other>>(N::parent.data(), N::child.data(), N::param.data(), P.line,
                                                        N::property.data(), N::object.data(), N::other.data());
  else if constexpr (P.rule == tree_rule::unset_key)
    diagnostic::unset_key<parent, param, P.line, text_v<N::other_param>, text_v<N::other>>(
        N::parent.data(), N::param.data(), P.line, N::other_param.data(), N::other.data());
  else if constexpr (P.rule == tree_rule::retry_count)
    diagnostic::retry_count<parent, P.line, P.retries>(N::parent.data(), P.line, P.retries);
  else if constexpr (P.rule == tree_rule::latch)
    diagnostic::latch<parent, child, P.line>(N::parent.data(), N::child.data(), P.line);
}

}  // namespace ezs::detail
