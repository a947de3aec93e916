// A warning at launch (sequence-restart, docs/troubleshooting.md#sequence-restart) for a child of a reactive
// `sequence`, in a compound skill's tree or the task's, that fails when the sequence starts it again: it needs, as
// it starts, the opposite of what it posted or of what a later child posted. A sequence starts its finished
// children again on every tick a later child still runs (docs/processors.md#sequence-skiros2-serial--). A
// warning, not an error: whether a later child runs for more than one tick is known only when it runs.
#pragma once

#include "ezskiros/runtime/launch_trees.hpp"
#include "ezskiros/runtime/report.hpp"
#include "ezskiros/runtime/skill_registry.hpp"

namespace ezs::runtime {

void check_sequence_restarts(const SkillRegistry& skills, const LaunchTrees& trees, Report& report);

}  // namespace ezs::runtime
