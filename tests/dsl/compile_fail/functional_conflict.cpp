// skiros:at is functional: a robot is at one place; two places in one set is a mistake.
// EXPECT-ALL: functional_property_has_two_values_for_one_subject__see_troubleshooting_md_functional_conflict
// EXPECT-GCC: in 'constexpr' expansion of 'ezs::check_description<Drive>\(\)'
// EXPECT-GCC: Tag = Drive::ezs_param_Robot
// EXPECT-CLANG: in call to '&skill.Robot->report_functional_conflict\(\)'
// EXPECT-CLANGD: static_assert expression is not an integral constant expression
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
