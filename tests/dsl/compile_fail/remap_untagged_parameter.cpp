// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// The child extends a skill and declares a parameter (Via) on the same line as the base's StartLocation, so
// neither one's declared type can be found by its line (docs/skiros2-idioms.md#extending-a-description), and a
// value bound to it cannot be checked. The remap is refused at the child<> call with what to do, not with an
// error from inside the check.
// EXPECT-GCC: no matching function for call to .child<MoveTo>\(ezs::remap_arg<ezs::fixed_string<4>{"Via"}, ezs::param<Shuffle::ezs_param_Elsewhere,
// EXPECT-GCC: child_parameter_declaration<.*>::found_by_its_line .with Name = ezs::remap_arg<{"Via"}, .*Child = MoveTo.' evaluated to .false.
// EXPECT-CLANG: no matching function for call to 'child'
// EXPECT-CLANG: because 'declared_on_a_line_of_its_own<MoveTo, remap_arg<{{86, 105, 97, 0}}
// EXPECT-CLANG: because 'child_parameter_declaration<MoveTo, ezs::fixed_string<4>{{86, 105, 97, 0}}, closest_param_t<MoveTo, ezs::fixed_string<4>{{86, 105, 97, 0}}> >::found_by_its_line' evaluated to false
// EXPECT-CLANGD: Line [0-9]+: no matching function for call to 'child'
#include "same_line_skills.hpp"

struct Shuffle : ezs::Skill<Shuffle> {
  static constexpr std::string_view name = "shuffle";
  EZS_REQUIRED(skiros::Location, StartLocation);
  EZS_REQUIRED(skiros::Location, Elsewhere);
  constexpr void description() {}
  constexpr auto expand() const {
#ifdef EZS_CLEAN_TWIN
    return ezs::child<MoveTo>(ezs::remap<"TargetLocation">(Elsewhere));
#else
    return ezs::child<MoveTo>(ezs::remap<"Via">(Elsewhere));  // <- error
#endif
  }
};
EZS_SKILL_CHECK(Shuffle);
