// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// The parent's parameter is a typo away from the child's (Objects for Object), so name matching misses it: the
// diagnostic names the child, its parameter, the child<> line and the parent parameter meant ("did you mean").
// EXPECT-ALL: required_child_parameter_is_not_provided__see_troubleshooting_md_unprovided_parameter
// EXPECT-GCC: ezs::diagnostic::unprovided\(.*\[with .*Parent = ezs::fixed_string<5>{"tidy"}; .*Child = ezs::fixed_string<15>{"wm_move_object"}; .*Parameter = ezs::fixed_string<7>{"Object"}; unsigned int Line = 24; .*DidYouMean = ezs::fixed_string<8>{"Objects"}\]
// EXPECT-CLANG: in call to 'unprovided\(&"tidy"\[0\], &"wm_move_object"\[0\], &"Object"\[0\], 24, &"Objects"\[0\]\)'
// EXPECT-CLANGD: static_assert expression is not an integral constant expression
// EXPECT-CLANGD-EDITOR: note: in call to 'unprovided\(&"tidy"\[0\], &"wm_move_object"\[0\], &"Object"\[0\], 24, &"Objects"\[0\]\)'
#include "wm_skills.hpp"

struct Tidy : ezs::Skill<Tidy> {
  static constexpr std::string_view name = "tidy";
  EZS_REQUIRED(skiros::Location, StartLocation);
  EZS_REQUIRED(skiros::Location, TargetLocation);
#ifdef EZS_CLEAN_TWIN
  EZS_REQUIRED(skiros::Product, Object);
#else
  EZS_REQUIRED(skiros::Product, Objects);
#endif
  constexpr void description() {}
  constexpr auto expand() const {
    return ezs::sequence(
        ezs::child<WmMoveObject>());
  }
};
EZS_SKILL_CHECK(Tidy);
