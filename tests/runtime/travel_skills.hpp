// Test skills that move a robot between locations, for the warnings about compound trees
// (test_description_warnings.cpp, test_sequence_restarts.cpp).
#pragma once

#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

namespace travel {

// Leave's post is about the robot's old place; Arrive's about the new one.
struct Leave : ezs::Skill<Leave> {
  static constexpr std::string_view name = "leave";
  EZS_REQUIRED(cora::Robot, Robot);
  EZS_REQUIRED(skiros::Location, From);
  constexpr void description() {
    pre += Robot.at(From);
    post += ~Robot.at(From);
  }
};
struct Arrive : ezs::Skill<Arrive> {
  static constexpr std::string_view name = "arrive";
  EZS_REQUIRED(cora::Robot, Robot);
  EZS_REQUIRED(skiros::Location, To);
  constexpr void description() { post += Robot.at(To); }
};
// A check: the robot is not there.
struct AwayFrom : ezs::Skill<AwayFrom> {
  static constexpr std::string_view name = "away_from";
  EZS_REQUIRED(cora::Robot, Robot);
  EZS_REQUIRED(skiros::Location, Place);
  constexpr void description() { pre += ~Robot.at(Place); }
};

}  // namespace travel
