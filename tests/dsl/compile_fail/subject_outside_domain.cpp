// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// Object.contain(Gripper): contain's domain is Scene, Location, EndEffector, ArmDevice or Robot; a Product is none.
// EXPECT-ALL: contain
// EXPECT-GCC: no matching function for call to .*::contain\(ezs::param<Pick::ezs_param_Gripper
// EXPECT-GCC: subject_in_domain<Property, Subject>
// EXPECT-GCC: C = skiros::Product. Required = ezs::union_of<cora::Robot, rparts::ArmDevice, rparts::EndEffector, skiros::Location, skiros::Scene>
// EXPECT-CLANG: no matching member function for call to 'contain'
// EXPECT-CLANG: because 'subject_in_domain<skiros::contain, ezs::subject<skiros::Product> >' evaluated to false
// EXPECT-CLANG: class_is_subsumed_by<Product, union_of<Robot, ArmDevice, EndEffector, Location, Scene>
// EXPECT-CLANGD: Line [0-9]+: no matching member function for call to 'contain'
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct Pick : ezs::Skill<Pick> {
  static constexpr std::string_view name = "pick";
  EZS_REQUIRED(skiros::Product, Object);
  EZS_REQUIRED(rparts::GripperEffector, Gripper);

  constexpr void description() {
#ifdef EZS_CLEAN_TWIN
    post += Gripper.contain(Object);
#else
    post += Object.contain(Gripper);  // <- error
#endif
  }
};
