// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// remap<"TargetLocation">(StartLocation) while the child's own StartLocation also matches the parent's by name:
// two child parameters bind one parent parameter (remaps of one child apply together, not in turn). Refused at
// the child<> call: the child parameter remapped, the parent parameter (which names the parent) and the child
// parameter that binds it too.
// EXPECT-GCC: no matching function for call to .child<WmMoveObject>\(ezs::remap_arg<ezs::fixed_string<15>{"TargetLocation"}, ezs::param<Shuffle::ezs_param_StartLocation,
// EXPECT-GCC: Binding::alone .with Binding = ezs::parent_parameter_binding<WmMoveObject::ezs_param_TargetLocation, Shuffle::ezs_param_StartLocation, WmMoveObject::ezs_param_StartLocation, false>.' evaluated to .false.
// EXPECT-CLANG: no matching function for call to 'child'
// EXPECT-CLANG: aka 'parent_parameter_binding<WmMoveObject::ezs_param_TargetLocation, Shuffle::ezs_param_StartLocation, WmMoveObject::ezs_param_StartLocation,
// EXPECT-CLANGD: Line [0-9]+: no matching function for call to 'child'
// EXPECT-CLANGD-EDITOR: because 'parent_parameter_binding<ezs_param_TargetLocation, ezs_param_StartLocation, ezs_param_StartLocation, false>::alone' evaluated to false
#include "wm_skills.hpp"

struct Shuffle : ezs::Skill<Shuffle> {
  static constexpr std::string_view name = "shuffle";
  EZS_REQUIRED(skiros::Location, StartLocation);
  EZS_REQUIRED(skiros::Location, Elsewhere);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() { pre += StartLocation.contain(Object); }
  constexpr auto expand() const {
#ifdef EZS_CLEAN_TWIN
    return ezs::child<WmMoveObject>(ezs::remap<"TargetLocation">(Elsewhere));
#else
    return ezs::child<WmMoveObject>(ezs::remap<"TargetLocation">(StartLocation));  // <- error
#endif
  }
};
EZS_SKILL_CHECK(Shuffle);
