// Warnings at launch for a child of a reactive `sequence`, in a compound skill's tree or the task's, that the
// sequence starts again on every tick a later child still runs (docs/processors.md#sequence-skiros2-serial--):
// sequence-restart where it then fails (the skill it starts with needs the opposite of what it left standing or
// of what a later child posted), sequence-rerun where it acts and nothing stops it (it does its work again).
// Warnings, not errors: whether a later child runs for more than one tick is known only when it runs.
#pragma once

#include "ezskiros/runtime/launch_trees.hpp"
#include "ezskiros/runtime/report.hpp"
#include "ezskiros/runtime/skill_registry.hpp"

namespace ezs::runtime {

void check_sequence_restarts(const SkillRegistry& skills, const LaunchTrees& trees, Report& report);

}  // namespace ezs::runtime
