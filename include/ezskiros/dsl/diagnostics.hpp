// The compile-time diagnostics of whole-description checks. Each is a deliberately non-constexpr function:
// calling it during constant evaluation fails the compilation, and the compiler prints its name, the
// parameter object it was called for (clang: '&skill.GraspPose->...'; g++: 'Tag = Pick::ezs_param_GraspPose')
// and the skill. Each name ends with its section of docs/troubleshooting.md.
//
// They do nothing at run time, where nothing calls them: the launch checker applies the same rules and
// reports through messages instead.
#pragma once

namespace ezs::diagnostic {

inline void inferred_parameter_is_not_linked_to_a_required_or_optional_one__see_troubleshooting_md_unlinked_inferred() {}
inline void condition_is_both_asserted_and_negated__see_troubleshooting_md_contradiction() {}
inline void functional_property_has_two_values_for_one_subject__see_troubleshooting_md_functional_conflict() {}
inline void parameter_name_declared_twice__see_troubleshooting_md_duplicate_parameter() {}
inline void too_many_parameters_in_one_skill__see_troubleshooting_md_capacity() {}
inline void too_many_conditions_in_one_set__see_troubleshooting_md_capacity() {}

}  // namespace ezs::diagnostic
