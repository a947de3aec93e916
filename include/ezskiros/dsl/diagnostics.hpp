// The compile-time diagnostics of whole-description checks. Each is a deliberately non-constexpr function:
// calling it during constant evaluation fails the compilation, and the compiler prints its name, the
// parameter object it was called for (clang: '&skill.GraspPose->...'; g++: 'Tag = Pick::ezs_param_GraspPose')
// and the skill; those about one condition name its property and classes too (condition_blame, below). Each
// name ends with its section of docs/troubleshooting.md.
//
// The tree rules' diagnostics are called from tree_diagnostics.hpp, which names the parent, the child, the
// parameter and the child<> line instead of a parameter object.
//
// They do nothing at run time, where nothing calls them: the launch checker applies the same rules and
// reports through messages instead.
#pragma once

namespace ezs::diagnostic {

// The tree rules' (tree_diagnostics.hpp calls them).
inline void required_child_parameter_is_not_provided__see_troubleshooting_md_unprovided_parameter() {}
inline void parent_and_child_parameter_classes_cannot_both_hold__see_troubleshooting_md_incompatible_classes() {}
inline void
pre_condition_contradicts_an_earlier_siblings_post_condition__see_troubleshooting_md_sibling_contradiction() {}

inline void inferred_parameter_is_not_linked_to_a_required_or_optional_one__see_troubleshooting_md_unlinked_inferred() {
}
inline void condition_is_both_asserted_and_negated__see_troubleshooting_md_contradiction() {}
inline void functional_property_has_two_values_for_one_subject__see_troubleshooting_md_functional_conflict() {}

/// What a diagnostic about one condition names first: its property and the classes it relates (for a data
/// condition, the property's datatype). Each condition record points at the `on_condition_v` of its property and
/// classes, and the blamed parameter calls it, so g++ prints the failing member with `[with Property =
/// skiros::contain; Subject = rparts::GripperEffector; Object = skiros::Product]` and clang prints the call with
/// its arguments, `contradicts(&"skiros:contain"[0], &"rparts:GripperEffector"[0], &"skiros:Product"[0])`,
/// after the parameter ('&skill.Gripper->report_contradiction(...)'). One object per (property, subject class,
/// object class) a skill library uses; nothing is instantiated per parameter.
struct condition_blame {
  constexpr virtual void contradiction() const = 0;
  constexpr virtual void functional_conflict() const = 0;
};
template <class Property, class Subject, class Object>
struct on_condition final : condition_blame {
  constexpr void contradiction() const override { contradicts(Property::curie, Subject::curie, Object::curie); }
  constexpr void functional_conflict() const override {
    has_two_values(Property::curie, Subject::curie, Object::curie);
  }
  // The arguments are for clang, which prints their values; g++ prints the template arguments instead.
  static constexpr void contradicts(const char* /*property*/, const char* /*subject*/, const char* /*object*/) {
    condition_is_both_asserted_and_negated__see_troubleshooting_md_contradiction();
  }
  static constexpr void has_two_values(const char* /*property*/, const char* /*subject*/, const char* /*object*/) {
    functional_property_has_two_values_for_one_subject__see_troubleshooting_md_functional_conflict();
  }
};
template <class Property, class Subject, class Object>
inline constexpr on_condition<Property, Subject, Object> on_condition_v{};

inline void parameter_name_declared_twice__see_troubleshooting_md_duplicate_parameter() {}
inline void generated_parameter_must_be_optional__see_troubleshooting_md_generate_not_optional() {}
inline void two_skills_share_a_name__see_troubleshooting_md_duplicate_skill() {}
inline void retry_count_is_outside_0_to_1000__see_troubleshooting_md_retry_count() {}
inline void latch_needs_a_skill_after_a_skill_in_a_sequence__see_troubleshooting_md_latch() {}
inline void unset_names_a_key_no_earlier_child_has__see_troubleshooting_md_unset_key() {}
inline void too_many_parameters_in_one_skill__see_troubleshooting_md_capacity() {}
inline void too_many_conditions_in_one_set__see_troubleshooting_md_capacity() {}
inline void too_many_term_relations_in_one_skill__see_troubleshooting_md_capacity() {}

}  // namespace ezs::diagnostic
