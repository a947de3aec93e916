// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// A value read from the launch configuration is typed by its read: c.get<skiros::Product>(...) bound to a
// parameter that needs a skiros:Location fails at the child<> call, before any configuration exists.
// EXPECT-GCC: no matching function for call to 'child<WmMoveObject>
// EXPECT-GCC: binding_check<Kind, Value, ChildParameterType>::fits .with Kind = ezs::binds_a_configured_value. Value = skiros::Product. ChildParameterType = skiros::Location.' evaluated to 'false'
// EXPECT-CLANG: binding_check<binds_a_configured_value, Product, Location>::fits' evaluated to false
// EXPECT-CLANGD: Line [0-9]+: no matching function for call to 'child'
#include <ezskiros/dsl/launch_tree.hpp>

#include "wm_skills.hpp"

struct Stash : ezs::Skill<Stash> {
  static constexpr std::string_view name = "stash";
  EZS_REQUIRED(skiros::Location, From);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {}
  ezs::any_tree expand(const ezs::LaunchConfig& c) const {
#ifdef EZS_CLEAN_TWIN
    return ezs::child<WmMoveObject>(ezs::remap<"StartLocation">(From), ezs::specify<"TargetLocation">(c.get<skiros::Location>("stash.target")));
#else
    return ezs::child<WmMoveObject>(ezs::remap<"StartLocation">(From), ezs::specify<"TargetLocation">(c.get<skiros::Product>("stash.target")));  // <- error
#endif
  }
};
EZS_SKILL_CHECK(Stash);
