// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// skiros::hasA(Object, Gripper) is Object.hasA(Gripper): the same check.
// EXPECT-ALL: hasA
// EXPECT-GCC: no matching function for call to 'skiros::hasA::hasA\(ezs::param<Pick::ezs_param_Object, skiros::Product, ezs::param_kind::required>&, ezs::param<Pick::ezs_param_Gripper, rparts::GripperEffector
// EXPECT-GCC: C = rparts::GripperEffector. Required = skiros::TransformationPose
// EXPECT-CLANG: no matching constructor for initialization of 'skiros::hasA'
// EXPECT-CLANG: class_is_subsumed_by<GripperEffector, TransformationPose>::value' evaluated to false
// EXPECT-CLANGD: Line [0-9]+: no matching constructor for initialization of 'skiros::hasA'
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct Pick : ezs::Skill<Pick> {
  static constexpr std::string_view name = "pick";
  EZS_INFERRED(skiros::GraspingPose, GraspPose);
  EZS_REQUIRED(skiros::Product, Object);
  EZS_REQUIRED(rparts::GripperEffector, Gripper);

  constexpr void description() {
#ifdef EZS_CLEAN_TWIN
    pre += skiros::hasA(Object, GraspPose);
#else
    pre += skiros::hasA(Object, Gripper);  // <- error
#endif
    post += Gripper.contain(Object);
  }
};
