// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// Matched by name: the parent's Object is a skiros:Location, the child's a skiros:Manipulatable; no element is both.
// EXPECT-ALL: parent_and_child_parameter_classes_cannot_both_hold__see_troubleshooting_md_incompatible_classes
// EXPECT-GCC: Tag = WmMoveObject::ezs_param_Object
// EXPECT-CLANG: in call to '&child.Object->report_incompatible_with_parent\(\)'
// EXPECT-CLANGD: static_assert expression is not an integral constant expression
#include "wm_skills.hpp"

struct Tidy : ezs::Skill<Tidy> {
  static constexpr std::string_view name = "tidy";
  EZS_REQUIRED(skiros::Location, StartLocation);
  EZS_REQUIRED(skiros::Location, TargetLocation);
#ifdef EZS_CLEAN_TWIN
  EZS_REQUIRED(skiros::Product, Object);
#else
  EZS_REQUIRED(skiros::Location, Object);
#endif
  constexpr void description() {}
  constexpr auto expand() const { return ezs::sequence(ezs::child<WmMoveObject>()); }
};
EZS_SKILL_CHECK(Tidy);
