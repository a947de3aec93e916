// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// A property can only be specified for an ezs::property_term parameter; Src is an element (skiros:Location).
// EXPECT-GCC: Kind = ezs::binds_a_property. Value = skiros::at. ChildParameterType = skiros::Location
// EXPECT-CLANG: binding_check<binds_a_property, at, Location>::fits' evaluated to false
// EXPECT-CLANGD: Line [0-9]+: no matching function for call to 'child'
#include "wm_skills.hpp"

struct Mark : ezs::Skill<Mark> {
  static constexpr std::string_view name = "mark";
  EZS_REQUIRED(skiros::Location, Here);
  EZS_REQUIRED(skiros::Location, There);
  constexpr void description() {}
  constexpr auto expand() const {
#ifdef EZS_CLEAN_TWIN
    return ezs::child<WmSetRelation>(ezs::remap<"Src">(Here), ezs::specify<"Relation">(skiros::at{}), ezs::remap<"Dst">(There));
#else
    return ezs::child<WmSetRelation>(ezs::specify<"Src">(skiros::at{}), ezs::specify<"Relation">(skiros::at{}), ezs::remap<"Dst">(There));  // <- error
#endif
  }
};
EZS_SKILL_CHECK(Mark);
