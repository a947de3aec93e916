// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// specify: RelationState is an xsd:boolean; Relation an ezs::property_term.
// EXPECT-GCC: Kind = ezs::binds_a_literal. Value = char\*. ChildParameterType = ezs::xsd::boolean
// EXPECT-CLANG: binding_check<binds_a_literal, char \*, boolean>::fits' evaluated to false
// EXPECT-CLANGD: Line [0-9]+: no matching function for call to 'child'
#include "wm_skills.hpp"

struct Mark : ezs::Skill<Mark> {
  static constexpr std::string_view name = "mark";
  EZS_REQUIRED(skiros::Location, Here);
  EZS_REQUIRED(skiros::Location, There);
  constexpr void description() {}
  constexpr auto expand() const {
#ifdef EZS_CLEAN_TWIN
    return ezs::child<WmSetRelation>(ezs::remap<"Src">(Here), ezs::specify<"Relation">(skiros::contain{}),
                                     ezs::remap<"Dst">(There), ezs::specify<"RelationState">(true));
#else
    return ezs::child<WmSetRelation>(ezs::remap<"Src">(Here), ezs::specify<"Relation">(skiros::contain{}), ezs::remap<"Dst">(There), ezs::specify<"RelationState">("yes"));  // <- error
#endif
  }
};
EZS_SKILL_CHECK(Mark);
