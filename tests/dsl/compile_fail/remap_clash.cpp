// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// remap<"TargetLocation">(StartLocation) while the child's own StartLocation also matches the parent's by name:
// two child parameters bind one parent parameter (remaps of one child apply together, not in turn).
// EXPECT-ALL: remap_makes_two_child_parameters_share_one_parent_parameter__see_troubleshooting_md_remap_clash
// EXPECT-GCC: ezs::diagnostic::remap_clash\(.*\[with .*Parent = ezs::fixed_string<8>{"shuffle"}; .*Child = ezs::fixed_string<15>{"wm_move_object"}; .*Parameter = ezs::fixed_string<14>{"StartLocation"}; unsigned int Line = 21; .*ParentParameter = ezs::fixed_string<14>{"StartLocation"}\]
// EXPECT-CLANG: in call to 'remap_clash\(&"shuffle"\[0\], &"wm_move_object"\[0\], &"StartLocation"\[0\], 21, &"StartLocation"\[0\]\)'
// EXPECT-CLANGD: static_assert expression is not an integral constant expression
#include "wm_skills.hpp"

struct Shuffle : ezs::Skill<Shuffle> {
  static constexpr std::string_view name = "shuffle";
  EZS_REQUIRED(skiros::Location, StartLocation);
  EZS_REQUIRED(skiros::Location, Elsewhere);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() { pre += StartLocation.contain(Object); }
  constexpr auto expand() const {
#ifdef EZS_CLEAN_TWIN
    return ezs::child<WmMoveObject>(ezs::remap<"TargetLocation">(Elsewhere));
#else
    return ezs::child<WmMoveObject>(ezs::remap<"TargetLocation">(StartLocation));
#endif
  }
};
EZS_SKILL_CHECK(Shuffle);
