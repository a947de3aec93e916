// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// Lift, inside a nested sequence, runs right after Release: its children are compared with the siblings before
// it, and the diagnostic names the nested child's line.
// EXPECT-ALL: pre_condition_contradicts_an_earlier_siblings_post_condition__see_troubleshooting_md_sibling_contradiction
// EXPECT-GCC: ezs::diagnostic::sibling_contradiction\(.*\[with .*Parent = ezs::fixed_string<7>{"juggle"}; .*Child = ezs::fixed_string<5>{"lift"}; .*Parameter = ezs::fixed_string<8>{"Gripper"}; unsigned int Line = 22; .*Property = ezs::fixed_string<15>{"skiros:contain"}; .*Object = ezs::fixed_string<7>{"Object"}; .*EarlierSibling = ezs::fixed_string<8>{"release"}\]
// EXPECT-CLANG: in call to 'sibling_contradiction\(&"juggle"\[0\], &"lift"\[0\], &"Gripper"\[0\], 22, &"skiros:contain"\[0\], &"Object"\[0\], &"release"\[0\]\)'
// EXPECT-CLANGD: static_assert expression is not an integral constant expression
#include "wm_skills.hpp"

struct Juggle : ezs::Skill<Juggle> {
  static constexpr std::string_view name = "juggle";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() { pre += Gripper.contain(Object); }
  constexpr auto expand() const {
#ifdef EZS_CLEAN_TWIN
    return ezs::sequence(ezs::sequence_star(ezs::child<Lift>()), ezs::child<Release>());
#else
    return ezs::sequence(ezs::child<Release>(),
                         ezs::sequence_star(
                             ezs::child<Lift>()));
#endif
  }
};
EZS_SKILL_CHECK(Juggle);
