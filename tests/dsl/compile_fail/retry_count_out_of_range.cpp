// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// retry_on_fail with a negative count (SkiROS2's -1, forever): refused where the tree is checked, naming its line.
// EXPECT-ALL: retry_count_is_outside_0_to_1000__see_troubleshooting_md_retry_count
// EXPECT-GCC: ezs::diagnostic::retry_count\(.*\[with .*Parent = ezs::fixed_string<8>{"persist"}; unsigned int Line = 20; int Retries = -1\]
// EXPECT-CLANG: in call to 'retry_count\(&"persist"\[0\], 20, -1\)'
// EXPECT-CLANG: EZS_SKILL_CHECK\(Persist\)
// EXPECT-CLANGD: static_assert expression is not an integral constant expression
#include "wm_skills.hpp"

struct Persist : ezs::Skill<Persist> {
  static constexpr std::string_view name = "persist";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() { pre += Gripper.contain(Object); }
  constexpr auto expand() const {
#ifdef EZS_CLEAN_TWIN
    return ezs::retry_on_fail(3, ezs::child<Release>());
#else
    return ezs::retry_on_fail(-1, ezs::child<Release>());  // the wrong line: g++ names it in the expansion chain
#endif
  }
};
EZS_SKILL_CHECK(Persist);
