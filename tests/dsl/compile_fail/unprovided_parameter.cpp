// The child requires Object; the parent has no Object, nothing remaps or specifies it, no earlier sibling grounds it.
// EXPECT-ALL: required_child_parameter_is_not_provided__see_troubleshooting_md_unprovided_parameter
// EXPECT-GCC: in 'constexpr' expansion of 'ezs::check_description<Tidy>\(\)'
// EXPECT-GCC: Tag = WmMoveObject::ezs_param_Object
// EXPECT-CLANG: in call to '&child.Object->report_required_not_provided\(\)'
// EXPECT-CLANGD: static_assert expression is not an integral constant expression
#include "wm_skills.hpp"

struct Tidy : ezs::Skill<Tidy> {
  static constexpr std::string_view name = "tidy";
  EZS_REQUIRED(skiros::Location, StartLocation);
  EZS_REQUIRED(skiros::Location, TargetLocation);
#ifdef EZS_CLEAN_TWIN
  EZS_REQUIRED(skiros::Product, Item);
#endif
  constexpr void description() {}
  constexpr auto expand() const {
#ifdef EZS_CLEAN_TWIN
    return ezs::child<WmMoveObject>(ezs::remap<"Object">(Item));
#else
    return ezs::child<WmMoveObject>();
#endif
  }
};
EZS_SKILL_CHECK(Tidy);
