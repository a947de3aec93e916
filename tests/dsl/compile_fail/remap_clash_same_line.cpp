// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// The child extends a skill and declares a parameter (Via) on the same line as the base's StartLocation, so
// neither one's declared type can be found by its line (docs/skiros2-idioms.md#extending-a-description). The
// clash with StartLocation is still refused at the child<> call: it is decided by the parameters' indices, and the
// diagnostic names the remapped child parameter and the parent's, where it cannot name StartLocation.
// EXPECT-GCC: no matching function for call to .child<MoveTo>\(ezs::remap_arg<ezs::fixed_string<15>{"TargetLocation"}, ezs::param<Shuffle::ezs_param_StartLocation,
// EXPECT-GCC: Binding = ezs::parent_parameter_binding<MoveTo::ezs_param_TargetLocation, Shuffle::ezs_param_StartLocation, ezs::none, false>
// EXPECT-CLANG: no matching function for call to 'child'
// EXPECT-CLANG: because 'parent_parameter_binding<ezs_param_TargetLocation, ezs_param_StartLocation, none, false>::alone' evaluated to false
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
    return ezs::child<MoveTo>(ezs::remap<"TargetLocation">(StartLocation));  // <- error
#endif
  }
};
EZS_SKILL_CHECK(Shuffle);
