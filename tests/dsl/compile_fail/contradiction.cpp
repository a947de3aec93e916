// The same condition asserted and negated in one set can never hold. Among several conditions on Gripper, the
// diagnostic names the property and both classes of the one that contradicts (g++: the template arguments;
// clang: the arguments, after the parameter). The EXPECT lines are regexes on one line each: not formatted.
// clang-format off
// EXPECT-ALL: condition_is_both_asserted_and_negated__see_troubleshooting_md_contradiction
// EXPECT-GCC: in 'constexpr' expansion of 'ezs::check_description<Place>\(\)'
// EXPECT-GCC: contradicts\(const char\*, const char\*, const char\*\) \[with Property = skiros::contain; Subject = rparts::GripperEffector; Object = skiros::Product\]' called in a constant expression
// EXPECT-CLANG: in call to 'contradicts\(&"skiros:contain"\[0\], &"rparts:GripperEffector"\[0\], &"skiros:Product"\[0\]\)'
// EXPECT-CLANG: in call to '&skill.Gripper->report_contradiction\(skill.skill_base::pre.skill_base::items_\[2\]\)'
// EXPECT-CLANG: EZS_SKILL_CHECK\(Place\)
// EXPECT-CLANGD: static_assert expression is not an integral constant expression
// EXPECT-CLANGD-EDITOR: note: in call to 'contradicts\(&"skiros:contain"\[0\], &"rparts:GripperEffector"\[0\], &"skiros:Product"\[0\]\)'
// EXPECT-CLANGD-EDITOR: note: in call to '&skill.Gripper->report_contradiction\(
// clang-format on
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct Place : ezs::Skill<Place> {
  static constexpr std::string_view name = "place";
  EZS_REQUIRED(skiros::Product, Object);
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Location, PlacingLocation);

  constexpr void description() {
    pre += Gripper.ContainerState() == "Empty";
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
