// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// SkiROS2's pick_fake: WmMoveObject with StartLocation->Container and TargetLocation->Gripper; one name
// misspelled. The message names the name written, the child, the closest parameter and all of them.
// EXPECT-GCC: no matching function for call to 'child<WmMoveObject>\(ezs::remap_arg<ezs::fixed_string<13>{"StartLocaton"}
// EXPECT-GCC: ClosestParameter = WmMoveObject::ezs_param_StartLocation. AllParameters = ezs::type_list<WmMoveObject::ezs_param_StartLocation, WmMoveObject::ezs_param_TargetLocation, WmMoveObject::ezs_param_Object>
// EXPECT-CLANG: no matching function for call to 'child'
// EXPECT-CLANG: child_parameter_lookup<.*WmMoveObject, ezs_param_StartLocation, type_list<ezs_param_StartLocation, ezs_param_TargetLocation, ezs_param_Object> >::found' evaluated to false
// EXPECT-CLANGD: Line [0-9]+: no matching function for call to 'child'
#include "wm_skills.hpp"

struct PickFake : ezs::Skill<PickFake> {
  static constexpr std::string_view name = "pick_fake";
  EZS_REQUIRED(skiros::Container, Container);
  EZS_REQUIRED(skiros::Location, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() { pre += Container.contain(Object); }
  constexpr auto expand() const {
    return ezs::sequence(
#ifdef EZS_CLEAN_TWIN
        ezs::child<WmMoveObject>(ezs::remap<"StartLocation">(Container), ezs::remap<"TargetLocation">(Gripper)),
#else
        ezs::child<WmMoveObject>(ezs::remap<"StartLocaton">(Container), ezs::remap<"TargetLocation">(Gripper)),  // <- error
#endif
        ezs::child<WmSetRelation>(ezs::remap<"Src">(Container), ezs::specify<"Relation">(skiros::contain{}),
                                  ezs::remap<"Dst">(Gripper), ezs::specify<"RelationState">(false)));
  }
};
EZS_SKILL_CHECK(PickFake);
