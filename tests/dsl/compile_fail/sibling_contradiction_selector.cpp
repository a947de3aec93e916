// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// After Release, both alternatives of the selector need the object in the gripper: the selector always fails,
// and the diagnostic names the first alternative's line.
// EXPECT-ALL: pre_condition_contradicts_an_earlier_siblings_post_condition__see_troubleshooting_md_sibling_contradiction
// EXPECT-GCC: ezs::diagnostic::sibling_contradiction\(.*\[with .*Parent = ezs::fixed_string<7>{"fumble"}; .*Child = ezs::fixed_string<5>{"lift"}; .*Parameter = ezs::fixed_string<8>{"Gripper"}; unsigned int Line = 22; .*Property = ezs::fixed_string<15>{"skiros:contain"}; .*Object = ezs::fixed_string<7>{"Object"}; .*EarlierSibling = ezs::fixed_string<8>{"release"}\]
// EXPECT-CLANG: in call to 'sibling_contradiction\(&"fumble"\[0\], &"lift"\[0\], &"Gripper"\[0\], 22, &"skiros:contain"\[0\], &"Object"\[0\], &"release"\[0\]\)'
// EXPECT-CLANGD: static_assert expression is not an integral constant expression
#include "wm_skills.hpp"

struct Fumble : ezs::Skill<Fumble> {
  static constexpr std::string_view name = "fumble";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() { pre += Gripper.contain(Object); }
  constexpr auto expand() const {
#ifdef EZS_CLEAN_TWIN  // an alternative that may succeed: the no_fail
    return ezs::sequence(ezs::child<Release>(), ezs::selector(ezs::child<Lift>(), ezs::no_fail(ezs::child<Lift>())));
#else
    return ezs::sequence(ezs::child<Release>(),
                         ezs::selector(
                             ezs::child<Lift>(),
                             ezs::retry_on_fail(1, ezs::child<Lift>())));
#endif
  }
};
EZS_SKILL_CHECK(Fumble);
