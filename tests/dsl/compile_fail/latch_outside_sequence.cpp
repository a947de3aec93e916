// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// ezs::latch in a parallel: the sibling before it has only just started, so its post-conditions cannot hold yet.
// EXPECT-ALL: latch_needs_a_skill_after_a_skill_in_a_sequence__see_troubleshooting_md_latch
// EXPECT-GCC: ezs::diagnostic::latch\(.*\[with .*Parent = ezs::fixed_string<10>{"hand_over"}; .*Child = ezs::fixed_string<8>{"release"}; unsigned int Line = 20\]
// EXPECT-CLANG: in call to 'latch\(&"hand_over"\[0\], &"release"\[0\], 20\)'
// EXPECT-CLANG: EZS_SKILL_CHECK\(HandOver\)
// EXPECT-CLANGD: static_assert expression is not an integral constant expression
#include "wm_skills.hpp"

struct HandOver : ezs::Skill<HandOver> {
  static constexpr std::string_view name = "hand_over";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() { pre += Gripper.contain(Object); }
  constexpr auto expand() const {
#ifdef EZS_CLEAN_TWIN
    return ezs::sequence(ezs::child<Lift>(), ezs::latch(ezs::child<Release>()));
#else
    return ezs::parallel_ff(ezs::child<Lift>(), ezs::latch(ezs::child<Release>()));  // the wrong line
#endif
  }
};
EZS_SKILL_CHECK(HandOver);
