// The same condition asserted and negated in one set can never hold.
// EXPECT-ALL: condition_is_both_asserted_and_negated__see_troubleshooting_md_contradiction
// EXPECT-GCC: in 'constexpr' expansion of 'ezs::check_description<Place>\(\)'
// EXPECT-GCC: Tag = Place::ezs_param_Gripper
// EXPECT-CLANG: in call to '&skill.Gripper->report_contradiction\(\)'
// EXPECT-CLANG: EZS_SKILL_CHECK\(Place\)
// EXPECT-CLANGD: static_assert expression is not an integral constant expression
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct Place : ezs::Skill<Place> {
  static constexpr std::string_view name = "place";
  EZS_REQUIRED(skiros::Product, Object);
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Location, PlacingLocation);

  constexpr void description() {
    pre += Gripper.contain(Object);
#ifdef EZS_CLEAN_TWIN
    post += ~Gripper.contain(Object);
#else
    pre += ~Gripper.contain(Object);
#endif
    post += PlacingLocation.contain(Object);
  }
};
EZS_SKILL_CHECK(Place);
