// Grounding (SkiROS2 auto-parametrisation): the inferred parameters of a skill found by joining its
// pre-conditions over the world model, starting from the bound parameters. Deterministic: candidates are
// tried in element-id order, the parameter with the fewest candidates first.
#pragma once

#include <string>

#include <ezskiros/dsl/skill_info.hpp>

#include "ezskiros/runtime/condition_eval.hpp"

namespace ezs::runtime {

struct GroundingResult {
  bool ok = false;
  Binding binding;  // all parameters bound when ok
  // When not ok: the inferred parameter with no value, and the pre-condition that excluded its last candidate.
  int failed_param = -1;
  int failed_condition = -1;  // index in the pre-conditions, -1 if no element of its class exists at all
  std::string message;        // "no skiros:GraspingPose X with Object.skiros:hasA(X) (line 24)"
};

/// `state_conditions`: also require the pre-conditions over bound parameters only (true when a skill is about
/// to start; false at launch, where they describe a state the task reaches later, such as place's
/// Gripper.contain(Object)).
GroundingResult ground(const skill_info& skill, const WorldModel& world, Binding bound, bool state_conditions = true);

}  // namespace ezs::runtime
