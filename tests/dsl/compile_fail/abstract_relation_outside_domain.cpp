// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// An abstract relation is checked like a relation: contain's domain is Scene, Location, EndEffector, ArmDevice or
// Robot, and a Product is none, so "can a product contain a gripper" is not a question the ontology can answer.
// EXPECT-ALL: contain
// EXPECT-GCC: no matching function for call to 'abstract_relation<skiros::contain>\(ezs::param<Grasp::ezs_param_Object, skiros::Product, ezs::param_kind::required>&, ezs::param<Grasp::ezs_param_Gripper, rparts::GripperEffector, ezs::param_kind::required>&\)'
// EXPECT-GCC: subject_in_domain<Property, Subject>
// EXPECT-GCC: C = skiros::Product. Required = ezs::union_of<cora::Robot, rparts::ArmDevice, rparts::EndEffector, skiros::Location, skiros::Scene>
// EXPECT-CLANG: no matching function for call to 'abstract_relation'
// EXPECT-CLANG: because 'subject_in_domain<skiros::contain, ezs::param<Grasp::ezs_param_Object, skiros::Product, ezs::param_kind::required> >' evaluated to false
// EXPECT-CLANGD: Line [0-9]+: no matching function for call to 'abstract_relation'
// clang-format on
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct Grasp : ezs::Skill<Grasp> {
  static constexpr std::string_view name = "grasp";
  EZS_REQUIRED(skiros::Product, Object);
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  constexpr void description() {
#ifdef EZS_CLEAN_TWIN
    pre += ezs::abstract_relation<skiros::contain>(Gripper, Object);
#else
    pre += ezs::abstract_relation<skiros::contain>(Object, Gripper);  // <- error
#endif
  }
};
EZS_SKILL_CHECK(Grasp);
