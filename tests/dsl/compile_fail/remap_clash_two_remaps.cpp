// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// Two remaps of one child to the same parent parameter: the move would start and end at Spot. Refused at the
// child<> call, naming both child parameters and the parent parameter.
// EXPECT-GCC: no matching function for call to .child<WmMoveObject>\(ezs::remap_arg<ezs::fixed_string<14>{"StartLocation"}, ezs::param<Rearrange::ezs_param_Spot,
// EXPECT-GCC: Binding::alone .with Binding = ezs::parent_parameter_binding<WmMoveObject::ezs_param_StartLocation, Rearrange::ezs_param_Spot, WmMoveObject::ezs_param_TargetLocation, false>.' evaluated to .false.
// EXPECT-CLANG: no matching function for call to 'child'
// EXPECT-CLANG: aka 'parent_parameter_binding<WmMoveObject::ezs_param_StartLocation, Rearrange::ezs_param_Spot, WmMoveObject::ezs_param_TargetLocation,
// EXPECT-CLANGD: Line [0-9]+: no matching function for call to 'child'
#include "wm_skills.hpp"

struct Rearrange : ezs::Skill<Rearrange> {
  static constexpr std::string_view name = "rearrange";
  EZS_REQUIRED(skiros::Location, Spot);
  EZS_REQUIRED(skiros::Location, Shelf);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() { pre += Spot.contain(Object); }
  constexpr auto expand() const {
#ifdef EZS_CLEAN_TWIN
    return ezs::child<WmMoveObject>(ezs::remap<"StartLocation">(Spot), ezs::remap<"TargetLocation">(Shelf));
#else
    return ezs::child<WmMoveObject>(ezs::remap<"StartLocation">(Spot), ezs::remap<"TargetLocation">(Spot));  // <- error
#endif
  }
};
EZS_SKILL_CHECK(Rearrange);
