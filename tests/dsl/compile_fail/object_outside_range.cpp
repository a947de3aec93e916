// Object.hasA(Gripper): hasA's range is skiros:TransformationPose; a GripperEffector is not one.
// EXPECT-ALL: hasA
// EXPECT-GCC: no matching function for call to .*::hasA\(ezs::param<Pick::ezs_param_Gripper, rparts::GripperEffector
// EXPECT-GCC: object_in_range<Property, Object>
// EXPECT-GCC: C = rparts::GripperEffector. Required = skiros::TransformationPose
// EXPECT-CLANG: no matching member function for call to 'hasA'
// EXPECT-CLANG: because 'object_in_range<skiros::hasA, ezs::param<Pick::ezs_param_Gripper, rparts::GripperEffector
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
