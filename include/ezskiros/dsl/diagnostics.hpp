// The compile-time diagnostics of whole-description checks. Each is a deliberately non-constexpr function:
// calling it during constant evaluation fails the compilation, and the compiler prints its name, the
// parameter object it was called for (clang: '&skill.GraspPose->...'; g++: 'Tag = Pick::ezs_param_GraspPose')
// and the skill. Each name ends with its section of docs/troubleshooting.md.
//
// They do nothing at run time, where nothing calls them: the launch checker applies the same rules and
// reports through messages instead.
#pragma once

namespace ezs::diagnostic {

inline void inferred_parameter_is_not_linked_to_a_required_or_optional_one__see_troubleshooting_md_unlinked_inferred() {
}
inline void condition_is_both_asserted_and_negated__see_troubleshooting_md_contradiction() {}
inline void functional_property_has_two_values_for_one_subject__see_troubleshooting_md_functional_conflict() {}
inline void parameter_name_declared_twice__see_troubleshooting_md_duplicate_parameter() {}
inline void child_parameter_bound_twice__see_troubleshooting_md_bound_twice() {}
inline void remap_makes_two_child_parameters_share_one_parent_parameter__see_troubleshooting_md_remap_clash() {}
inline void required_child_parameter_is_not_provided__see_troubleshooting_md_unprovided_parameter() {}
inline void parent_and_child_parameter_classes_cannot_both_hold__see_troubleshooting_md_incompatible_classes() {}
inline void
pre_condition_contradicts_an_earlier_siblings_post_condition__see_troubleshooting_md_sibling_contradiction() {}
inline void two_skills_share_a_name__see_troubleshooting_md_duplicate_skill() {}
inline void retry_count_is_outside_0_to_1000__see_troubleshooting_md_retry_count() {}
inline void too_many_nodes_in_one_tree__see_troubleshooting_md_capacity() {}
inline void too_many_parameters_in_one_skill__see_troubleshooting_md_capacity() {}
inline void too_many_conditions_in_one_set__see_troubleshooting_md_capacity() {}
inline void too_many_term_relations_in_one_skill__see_troubleshooting_md_capacity() {}

}  // namespace ezs::diagnostic
