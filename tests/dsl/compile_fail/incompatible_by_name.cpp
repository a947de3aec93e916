// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// Matched by name: the parent's Object is a skiros:Location, the child's a skiros:Manipulatable; no element is both.
// EXPECT-ALL: parent_and_child_parameter_classes_cannot_both_hold__see_troubleshooting_md_incompatible_classes
// EXPECT-GCC: ezs::diagnostic::incompatible\(.*\[with .*Parent = ezs::fixed_string<5>{"tidy"}; .*Child = ezs::fixed_string<15>{"wm_move_object"}; .*Parameter = ezs::fixed_string<7>{"Object"}; unsigned int Line = 20; .*ChildClass = ezs::fixed_string<21>{"skiros:Manipulatable"}; .*ParentParameter = ezs::fixed_string<7>{"Object"}; .*ParentClass = ezs::fixed_string<16>{"skiros:Location"}\]
// EXPECT-CLANG: in call to 'incompatible\(&"tidy"\[0\], &"wm_move_object"\[0\], &"Object"\[0\], 20, &"skiros:Manipulatable"\[0\], &"Object"\[0\], &"skiros:Location"\[0\]\)'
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
