// The task's state followed from the scene (docs/launch-checks.md#the-tasks-state): a skill of the task whose
// pre-condition, over the elements the task binds, does not hold in the scene and that no skill the task may run
// before it can have made true. Such a skill fails as it starts, after everything before it has run: place
// before pick, or the place of an object no earlier skill picked.
#pragma once

#include <optional>
#include <vector>

#include "ezskiros/runtime/condition_eval.hpp"
#include "ezskiros/runtime/launch_checker.hpp"

namespace ezs::runtime {

/// `bindings[i]`: the values the task binds node i's parameters to, where the node is a skill whose arguments
/// are usable (task_checks.cpp); nothing for the others. `started`, where given, gets each skill followed.
void check_task_state(const LaunchInputs& in, const LaunchTrees& trees,
                      const std::vector<std::optional<Binding>>& bindings, Report& report,
                      StartedSkills* started = nullptr);

}  // namespace ezs::runtime
