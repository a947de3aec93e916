// A skill extending another whose own parameter (Via) is declared on the same line as the base's StartLocation,
// so neither one's declared type can be found by its line (docs/skiros2-idioms.md#extending-a-description). Kept
// on one line on purpose: not formatted.
#pragma once
// clang-format off
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct Move : ezs::Skill<Move> { static constexpr std::string_view name = "move"; EZS_REQUIRED(skiros::Location, StartLocation); constexpr void description() {} }; struct MoveTo : Move { static constexpr std::string_view name = "move_to"; EZS_OPTIONAL(skiros::Location, Via);
  EZS_REQUIRED(skiros::Location, TargetLocation);
  constexpr void description() {}
};
// clang-format on
