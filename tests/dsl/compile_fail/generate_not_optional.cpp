// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// generate(P) says the skill creates P's element; a required parameter is an element the caller gives, so it
// exists before the skill starts. Generated parameters are EZS_OPTIONAL.
// EXPECT-ALL: generated_parameter_must_be_optional__see_troubleshooting_md_generate_not_optional
// EXPECT-GCC: in 'constexpr' expansion of 'ezs::check_description<Spawn>\(\)'
// EXPECT-GCC: Tag = Spawn::ezs_param_Object
// EXPECT-CLANG: in call to '&skill.Object->report_generated_not_optional\(\)'
// EXPECT-CLANGD: static_assert expression is not an integral constant expression
// EXPECT-CLANGD-EDITOR: note: in call to '&skill.Object->report_generated_not_optional\(\)'
// clang-format on
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct Spawn : ezs::Skill<Spawn> {
  static constexpr std::string_view name = "spawn";
  EZS_REQUIRED(skiros::Location, Container);
#ifdef EZS_CLEAN_TWIN
  EZS_OPTIONAL(skiros::Product, Object);
#else
  EZS_REQUIRED(skiros::Product, Object);
#endif
  constexpr void description() {
    post += ezs::generate(Object);
    post += Container.contain(Object);
  }
};
EZS_SKILL_CHECK(Spawn);
