// GraspPose is inferred, but no pre-condition links it to a required or optional parameter: grounding has
// nothing to start from.
// EXPECT-ALL: inferred_parameter_is_not_linked_to_a_required_or_optional_one__see_troubleshooting_md_unlinked_inferred
// EXPECT-GCC: in 'constexpr' expansion of 'ezs::check_description<Pick>\(\)'
// EXPECT-GCC: Tag = Pick::ezs_param_GraspPose
// EXPECT-CLANG: in call to '&skill.GraspPose->report_unlinked_inferred_parameter\(\)'
// EXPECT-CLANG: EZS_SKILL_CHECK\(Pick\)
// EXPECT-CLANGD: static_assert expression is not an integral constant expression
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct Pick : ezs::Skill<Pick> {
  static constexpr std::string_view name = "pick";
  EZS_INFERRED(skiros::Location, ObjectLocation);
  EZS_INFERRED(skiros::GraspingPose, GraspPose);
  EZS_REQUIRED(skiros::Product, Object);
  EZS_REQUIRED(rparts::GripperEffector, Gripper);

  constexpr void description() {
    pre += ObjectLocation.contain(Object);
#ifdef EZS_CLEAN_TWIN
    pre += Object.hasA(GraspPose);
#else
    post += Object.hasA(GraspPose);  // a post-condition grounds nothing
#endif
    post += Gripper.contain(Object);
  }
};
EZS_SKILL_CHECK(Pick);
