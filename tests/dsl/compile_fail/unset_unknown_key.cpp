// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// ezs::unset of a key no earlier child has (a typo of Object): nothing was ever set under it.
// EXPECT-ALL: unset_names_a_key_no_earlier_child_has__see_troubleshooting_md_unset_key
// EXPECT-GCC: ezs::diagnostic::unset_key\(.*\[with .*Parent = ezs::fixed_string<16>{"move_and_forget"}; .*Key = ezs::fixed_string<7>{"Objetc"}; unsigned int Line = 21; .*DidYouMean = ezs::fixed_string<7>{"Object"}; .*OfChild = ezs::fixed_string<15>{"wm_move_object"}\]
// EXPECT-CLANG: in call to 'unset_key\(&"move_and_forget"\[0\], .*, 21, &"Object"\[0\], &"wm_move_object"\[0\]\)'
// EXPECT-CLANG: EZS_SKILL_CHECK\(MoveAndForget\)
// EXPECT-CLANGD: static_assert expression is not an integral constant expression
#include "wm_skills.hpp"

struct MoveAndForget : ezs::Skill<MoveAndForget> {
  static constexpr std::string_view name = "move_and_forget";
  EZS_REQUIRED(skiros::Location, StartLocation);
  EZS_REQUIRED(skiros::Location, TargetLocation);
  EZS_OPTIONAL(skiros::Manipulatable, Object);
  constexpr void description() {}
  constexpr auto expand() const {
#ifdef EZS_CLEAN_TWIN
    return ezs::sequence(ezs::child<WmMoveObject>(), ezs::unset<"Object">());
#else
    return ezs::sequence(ezs::child<WmMoveObject>(), ezs::unset<"Objetc">());
#endif
  }
};
EZS_SKILL_CHECK(MoveAndForget);
