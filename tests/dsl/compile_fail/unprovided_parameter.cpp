// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// The child requires Object; the parent has no Object, nothing remaps or specifies it, no earlier sibling grounds it.
// EXPECT-ALL: required_child_parameter_is_not_provided__see_troubleshooting_md_unprovided_parameter
// EXPECT-GCC: in 'constexpr' expansion of 'ezs::check_description<Tidy>\(\)'
// EXPECT-GCC: ezs::diagnostic::unprovided\(.*\[with .*Parent = ezs::fixed_string<5>{"tidy"}; .*Child = ezs::fixed_string<15>{"wm_move_object"}; .*Parameter = ezs::fixed_string<7>{"Object"}; unsigned int Line = 23; .*DidYouMean = ezs::fixed_string<1>{""}\]
// EXPECT-CLANG: in call to 'unprovided\(&"tidy"\[0\], &"wm_move_object"\[0\], &"Object"\[0\], 23, &""\[0\]\)'
// EXPECT-CLANGD: static_assert expression is not an integral constant expression
#include "wm_skills.hpp"

struct Tidy : ezs::Skill<Tidy> {
  static constexpr std::string_view name = "tidy";
  EZS_REQUIRED(skiros::Location, StartLocation);
  EZS_REQUIRED(skiros::Location, TargetLocation);
#ifdef EZS_CLEAN_TWIN
  EZS_REQUIRED(skiros::Product, Item);
#endif
  constexpr void description() {}
  constexpr auto expand() const {
#ifdef EZS_CLEAN_TWIN
    return ezs::child<WmMoveObject>(ezs::remap<"Object">(Item));
#else
    return ezs::child<WmMoveObject>();
#endif
  }
};
EZS_SKILL_CHECK(Tidy);
