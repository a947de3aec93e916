// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// Leave ends with the robot no longer at Home; Arrive, next, needs it at Home (both remapped to the parent's Home).
// The diagnostic names the condition's subject (the robot), its property and its object as the child calls it.
// EXPECT-ALL: pre_condition_contradicts_an_earlier_siblings_post_condition__see_troubleshooting_md_sibling_contradiction
// EXPECT-GCC: ezs::diagnostic::sibling_contradiction\(.*\[with .*Parent = ezs::fixed_string<7>{"bounce"}; .*Child = ezs::fixed_string<7>{"arrive"}; .*Parameter = ezs::fixed_string<6>{"Robot"}; unsigned int Line = 39; .*Property = ezs::fixed_string<10>{"skiros:at"}; .*Object = ezs::fixed_string<3>{"At"}; .*EarlierSibling = ezs::fixed_string<6>{"leave"}\]
// EXPECT-CLANG: in call to 'sibling_contradiction\(&"bounce"\[0\], &"arrive"\[0\], &"Robot"\[0\], 39, &"skiros:at"\[0\], &"At"\[0\], &"leave"\[0\]\)'
// EXPECT-CLANGD: static_assert expression is not an integral constant expression
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct Leave : ezs::Skill<Leave> {
  static constexpr std::string_view name = "leave";
  EZS_ROBOT(sumo::Agent, Robot);
  EZS_REQUIRED(skiros::Location, From);
  constexpr void description() {
    pre += Robot.at(From);
    post += ~Robot.at(From);
  }
};
struct Arrive : ezs::Skill<Arrive> {
  static constexpr std::string_view name = "arrive";
  EZS_ROBOT(sumo::Agent, Robot);
  EZS_REQUIRED(skiros::Location, At);
  constexpr void description() { pre += Robot.at(At); }
};
struct Bounce : ezs::Skill<Bounce> {
  static constexpr std::string_view name = "bounce";
  EZS_ROBOT(sumo::Agent, Robot);
  EZS_REQUIRED(skiros::Location, Home);
  EZS_REQUIRED(skiros::Location, Elsewhere);
  constexpr void description() {}
  constexpr auto expand() const {
    return ezs::sequence(
        ezs::child<Leave>(ezs::remap<"From">(Home)),
#ifdef EZS_CLEAN_TWIN
        ezs::child<Arrive>(ezs::remap<"At">(Elsewhere)));
#else
        ezs::child<Arrive>(ezs::remap<"At">(Home)));
#endif
  }
};
EZS_SKILL_CHECK(Bounce);
