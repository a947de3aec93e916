// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// Object.hasA(Gripper): a GripperEffector is in hasA's range (a robot hasA its gripper), but a manipulatable thing
// hasA only poses (owl:allValuesFrom on skiros:Manipulatable): a Product's hasA cannot be a gripper.
// EXPECT-ALL: hasA
// EXPECT-GCC: no matching function for call to .*::hasA\(ezs::param<Pick::ezs_param_Gripper, rparts::GripperEffector
// EXPECT-GCC: object_allowed_for_subject<Property, Subject, Object>
// EXPECT-GCC: C = rparts::GripperEffector. Required = skiros::TransformationPose
// EXPECT-CLANG: no matching member function for call to 'hasA'
// EXPECT-CLANG: because 'object_allowed_for_subject<skiros::hasA, ezs::subject<skiros::Product>, ezs::param<Pick::ezs_param_Gripper, rparts::GripperEffector
// EXPECT-CLANG: class_is_subsumed_by<GripperEffector, TransformationPose>::value' evaluated to false
// EXPECT-CLANGD: Line [0-9]+: no matching member function for call to 'hasA'
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct Pick : ezs::Skill<Pick> {
  static constexpr std::string_view name = "pick";
  EZS_INFERRED(skiros::GraspingPose, GraspPose);
  EZS_REQUIRED(skiros::Product, Object);
  EZS_REQUIRED(rparts::GripperEffector, Gripper);

  constexpr void description() {
#ifdef EZS_CLEAN_TWIN
    pre += Object.hasA(GraspPose);
#else
    pre += Object.hasA(Gripper);  // <- error
#endif
    post += Gripper.contain(Object);
  }
};
