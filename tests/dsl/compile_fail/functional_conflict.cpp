// skiros:at is functional: a robot is at one place; two places in one set is a mistake.
// EXPECT-ALL: functional_property_has_two_values_for_one_subject__see_troubleshooting_md_functional_conflict
// EXPECT-GCC: in 'constexpr' expansion of 'ezs::check_description<Drive>\(\)'
// clang-format off
// EXPECT-GCC: has_two_values\(const char\*, const char\*, const char\*\) \[with Property = skiros::at; Subject = cora::Robot; Object = skiros::Location\]' called in a constant expression
// EXPECT-CLANG: in call to 'has_two_values\(&"skiros:at"\[0\], &"cora:Robot"\[0\], &"skiros:Location"\[0\]\)'
// EXPECT-CLANG: in call to '&skill.Robot->report_functional_conflict\(skill.skill_base::pre.skill_base::items_\[1\]\)'
// EXPECT-CLANGD: static_assert expression is not an integral constant expression
// EXPECT-CLANGD-EDITOR: note: in call to 'has_two_values\(&"skiros:at"\[0\], &"cora:Robot"\[0\], &"skiros:Location"\[0\]\)'
// clang-format on
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct Drive : ezs::Skill<Drive> {
  static constexpr std::string_view name = "drive";
  EZS_REQUIRED(cora::Robot, Robot);
  EZS_REQUIRED(skiros::Location, Start);
  EZS_REQUIRED(skiros::Location, Target);

  constexpr void description() {
    pre += Robot.at(Start);
#ifdef EZS_CLEAN_TWIN
    post += Robot.at(Target);
#else
    pre += Robot.at(Target);
#endif
  }
};
EZS_SKILL_CHECK(Drive);
