// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// The same child parameter remapped twice: which one holds? Refused at the child<> call, naming the parent's
// parameters (in the call's arguments), the child's parameter and how often it is bound.
// EXPECT-GCC: no matching function for call to .child<WmMoveObject>\(ezs::remap_arg<ezs::fixed_string<14>{"StartLocation"}, ezs::param<PickFake::ezs_param_Container,
// EXPECT-GCC: Bindings::once .with Bindings = ezs::child_parameter_bindings<WmMoveObject::ezs_param_StartLocation, 2>.' evaluated to .false.
// EXPECT-CLANG: no matching function for call to 'child'
// EXPECT-CLANG: because 'child_parameter_bindings<ezs_param_StartLocation, 2>::once' evaluated to false
// EXPECT-CLANGD: Line [0-9]+: no matching function for call to 'child'
// EXPECT-CLANGD-EDITOR: because 'child_parameter_bindings<ezs_param_StartLocation, 2>::once' evaluated to false
#include "wm_skills.hpp"

struct PickFake : ezs::Skill<PickFake> {
  static constexpr std::string_view name = "pick_fake";
  EZS_REQUIRED(skiros::Container, Container);
  EZS_REQUIRED(skiros::Location, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() { pre += Container.contain(Object); }
  constexpr auto expand() const {
#ifdef EZS_CLEAN_TWIN
    return ezs::child<WmMoveObject>(ezs::remap<"StartLocation">(Container), ezs::remap<"TargetLocation">(Gripper));
#else
    return ezs::child<WmMoveObject>(ezs::remap<"StartLocation">(Container), ezs::remap<"StartLocation">(Gripper));  // <- error
#endif
  }
};
EZS_SKILL_CHECK(PickFake);
