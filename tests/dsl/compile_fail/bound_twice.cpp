// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// The same child parameter remapped twice: which one holds?
// EXPECT-ALL: child_parameter_bound_twice__see_troubleshooting_md_bound_twice
// EXPECT-GCC: in 'constexpr' expansion of 'ezs::check_description<PickFake>\(\)'
// EXPECT-GCC: ezs::diagnostic::bound_twice\(.*\[with .*Parent = ezs::fixed_string<10>{"pick_fake"}; .*Child = ezs::fixed_string<15>{"wm_move_object"}; .*Parameter = ezs::fixed_string<14>{"StartLocation"}; unsigned int Line = 22\]
// EXPECT-CLANG: in call to 'bound_twice\(&"pick_fake"\[0\], &"wm_move_object"\[0\], &"StartLocation"\[0\], 22\)'
// EXPECT-CLANG: EZS_SKILL_CHECK\(PickFake\)
// EXPECT-CLANGD: static_assert expression is not an integral constant expression
#include "wm_skills.hpp"

struct PickFake : ezs::Skill<PickFake> {
  static constexpr std::string_view name = "pick_fake";
  EZS_REQUIRED(skiros::Container, Container);
  EZS_REQUIRED(skiros::Location, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() { pre += Container.contain(Object); }
  constexpr auto expand() const {
#ifdef EZS_CLEAN_TWIN
    return ezs::child<WmMoveObject>(ezs::remap<"StartLocation">(Container), ezs::remap<"TargetLocation">(Gripper));
#else
    return ezs::child<WmMoveObject>(ezs::remap<"StartLocation">(Container), ezs::remap<"StartLocation">(Gripper));
#endif
  }
};
EZS_SKILL_CHECK(PickFake);
