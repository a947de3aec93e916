// A primitive that takes an object into the gripper: it needs the gripper not to hold it (a negated
// pre-condition) and then holds it. The executor's tests run it; the task-state tests check it at launch.
#pragma once

#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

namespace ezs_test {

inline constexpr unsigned kTakePreLine = __LINE__ + 6;  // the line of its pre-condition
struct Take : ezs::Skill<Take> {
  static constexpr std::string_view name = "take";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {
    pre += ~Gripper.contain(Object);
    post += Gripper.contain(Object);
  }
};

}  // namespace ezs_test
