// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// A skill extending another redeclares one of its parameters: two parameters named Object.
// EXPECT-ALL: parameter_name_declared_twice__see_troubleshooting_md_duplicate_parameter
// EXPECT-GCC: in 'constexpr' expansion of 'ezs::check_description<PickCarefully>\(\)'
// EXPECT-GCC: Tag = PickCarefully::ezs_param_Object
// EXPECT-CLANG: in call to '&skill.Object->report_duplicate_name\(\)'
// EXPECT-CLANGD: static_assert expression is not an integral constant expression
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct Pick : ezs::Skill<Pick> {
  static constexpr std::string_view name = "pick";
  EZS_REQUIRED(skiros::Product, Object);
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  constexpr void description() { post += Gripper.contain(Object); }
};

struct PickCarefully : Pick {
  static constexpr std::string_view name = "pick_carefully";
#ifdef EZS_CLEAN_TWIN
  EZS_OPTIONAL(skiros::Product, Spare);
#else
  EZS_OPTIONAL(skiros::Product, Object);
#endif
  constexpr void description() { Pick::description(); }
};
EZS_SKILL_CHECK(PickCarefully);
