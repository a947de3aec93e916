// stow: a compound skill whose tree depends on launch configuration, the way SkiROS2 skills take a place or a
// robot from their configuration (the EzSkiROS paper's Listing 2 specifies a child's parameter from it). The
// launch check traces both of its alternatives and holds the configured place against the scene
// (docs/launch-checks.md#configured-values).
#pragma once

#include <ezskiros/dsl/launch_tree.hpp>
#include <ezskiros/library/pick_place.hpp>

namespace ezs::library {

/// Picks the object, then places it where `stow.location` says (a skiros:Location of the scene), or, with
/// `stow.release: hold`, keeps holding it.
struct Stow : ezs::Skill<Stow> {
  static constexpr std::string_view name = "stow";
  EZS_REQUIRED(skiros::Product, Object);
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  constexpr void description() {}

  ezs::any_tree expand(const ezs::LaunchConfig& c) const {
    if (c.choice("stow.release", {"place", "hold"}, "place") == "hold") return ezs::sequence_star(ezs::child<Pick>());
    return ezs::sequence_star(
        ezs::child<Pick>(),
        ezs::child<Place>(ezs::specify<"PlacingLocation">(c.get<skiros::Location>("stow.location"))));
  }
};

}  // namespace ezs::library
