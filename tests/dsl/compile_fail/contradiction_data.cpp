// `x == v` and `x != v` in one set contradict each other too.
// clang-format off
// EXPECT-ALL: condition_is_both_asserted_and_negated__see_troubleshooting_md_contradiction
// EXPECT-GCC: \[with Property = skiros::ContainerState; Subject = rparts::GripperEffector; Object = ezs::xsd::string\]' called in a constant expression
// EXPECT-CLANG: in call to 'contradicts\(&"skiros:ContainerState"\[0\], &"rparts:GripperEffector"\[0\], &"xsd:string"\[0\]\)'
// EXPECT-CLANG: in call to '&skill.Gripper->report_contradiction\(
// EXPECT-CLANGD: static_assert expression is not an integral constant expression
// EXPECT-CLANGD-EDITOR: note: in call to 'contradicts\(&"skiros:ContainerState"\[0\], &"rparts:GripperEffector"\[0\], &"xsd:string"\[0\]\)'
// clang-format on
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct Grip : ezs::Skill<Grip> {
  static constexpr std::string_view name = "grip";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);

  constexpr void description() {
    pre += Gripper.ContainerState() == "Empty";
#ifdef EZS_CLEAN_TWIN
    post += Gripper.ContainerState() != "Empty";
#else
    pre += Gripper.ContainerState() != "Empty";
#endif
  }
};
EZS_SKILL_CHECK(Grip);
