// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// A remap whose parent and child parameter classes cannot both hold for one element: a Product is never a
// Location (neither is a subclass of the other).
// EXPECT-GCC: no matching function for call to 'child<WmMoveObject>
// EXPECT-GCC: binding_check<Kind, Value, ChildParameterType>::fits .with Kind = ezs::binds_a_parameter. Value = skiros::Product. ChildParameterType = skiros::Location.' evaluated to 'false'
// EXPECT-CLANG: binding_check<binds_a_parameter, Product, Location>::fits' evaluated to false
// EXPECT-CLANGD: Line [0-9]+: no matching function for call to 'child'
#include "wm_skills.hpp"

struct Stash : ezs::Skill<Stash> {
  static constexpr std::string_view name = "stash";
  EZS_REQUIRED(skiros::Location, From);
  EZS_REQUIRED(skiros::Container, Box);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() { pre += From.contain(Object); }
  constexpr auto expand() const {
#ifdef EZS_CLEAN_TWIN
    return ezs::child<WmMoveObject>(ezs::remap<"StartLocation">(From), ezs::remap<"TargetLocation">(Box));
#else
    return ezs::child<WmMoveObject>(ezs::remap<"StartLocation">(From), ezs::remap<"TargetLocation">(Object));  // <- error
#endif
  }
};
EZS_SKILL_CHECK(Stash);
