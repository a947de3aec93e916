// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// Object.at(Gripper): at's range is skiros:Location; a GripperEffector is not one.
// EXPECT-ALL: at
// EXPECT-GCC: no matching function for call to .*::at\(ezs::param<Pick::ezs_param_Gripper, rparts::GripperEffector
// EXPECT-GCC: object_in_range<Property, Object>
// EXPECT-GCC: C = rparts::GripperEffector. Required = skiros::Location
// EXPECT-CLANG: no matching member function for call to 'at'
// EXPECT-CLANG: because 'object_in_range<skiros::at, ezs::param<Pick::ezs_param_Gripper, rparts::GripperEffector
// EXPECT-CLANG: class_is_subsumed_by<GripperEffector, Location>::value' evaluated to false
// EXPECT-CLANGD: Line [0-9]+: no matching member function for call to 'at'
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct Pick : ezs::Skill<Pick> {
  static constexpr std::string_view name = "pick";
  EZS_INFERRED(skiros::Location, ObjectLocation);
  EZS_REQUIRED(skiros::Product, Object);
  EZS_REQUIRED(rparts::GripperEffector, Gripper);

  constexpr void description() {
#ifdef EZS_CLEAN_TWIN
    pre += Object.at(ObjectLocation);
#else
    pre += Object.at(Gripper);  // <- error
#endif
    post += Gripper.contain(Object);
  }
};
