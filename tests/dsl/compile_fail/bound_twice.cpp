// The same child parameter remapped twice: which one holds?
// EXPECT-ALL: child_parameter_bound_twice__see_troubleshooting_md_bound_twice
// EXPECT-GCC: in 'constexpr' expansion of 'ezs::check_description<PickFake>\(\)'
// EXPECT-GCC: Tag = WmMoveObject::ezs_param_StartLocation
// EXPECT-CLANG: in call to '&child.StartLocation->report_bound_twice\(\)'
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
