// pick_and_place_each: a compound skill whose tree is built when it starts, from its parameters' values, the way
// a SkiROS2 skill with `_expand_on_start` makes one child per value of a multi-valued parameter. The launch check
// traces it and holds a task's objects and targets against the scene; when it starts, its tree is built from
// the values it has then, checked, and run (docs/skiros2-idioms.md#trees-built-at-start).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <ezskiros/dsl/start_values.hpp>
#include <ezskiros/library/pick_place.hpp>

namespace ezs::library {

/// Each object of `Objects` to the location at the same place in `Targets`, one after the other
/// (`Objects="skiros:Product-9 skiros:Product-16" Targets="skiros:TableSpot-7 skiros:TableSpot-6"`).
struct PickAndPlaceEach : ezs::Skill<PickAndPlaceEach> {
  static constexpr std::string_view name = "pick_and_place_each";
  EZS_REQUIRED(ezs::xsd::string, Objects);  // skiros:Product ids, separated by spaces or commas
  EZS_REQUIRED(ezs::xsd::string, Targets);  // skiros:Location ids, one per object
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  constexpr void description() {}

  ezs::any_tree expand(const ezs::StartValues& v) const {
    const auto objects = v.elements<skiros::Product>(Objects);
    const auto targets = v.elements<skiros::Location>(Targets);
    if (objects.size() != targets.size())
      throw std::invalid_argument(std::to_string(objects.size()) + " object(s) but " + std::to_string(targets.size()) +
                                  " target(s): Targets needs one location per object");
    std::vector<ezs::any_tree> each;
    for (std::size_t i = 0; i < objects.size(); ++i)
      each.emplace_back(
          ezs::child<PickAndPlace>(ezs::specify<"Object">(objects[i]), ezs::specify<"Target">(targets[i])));
    return ezs::sequence_star(std::move(each));
  }
};

}  // namespace ezs::library
