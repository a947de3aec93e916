// What compiles but is usually a mistake in a skill's description, warned about at launch for every registered
// skill (docs/troubleshooting.md has a section per code): the same condition twice in one set
// (duplicate-condition); one condition both a pre- and a post-condition (pre-and-post: it holds throughout, so it
// is usually meant as a hold condition); a compound skill whose tree never establishes one of its own
// post-conditions (post-not-established), in its one tree or in each launch trace of a tree built at start.
// Warnings, not errors: each can be meant. What the processors' tick rules make fail is sequence_restarts.hpp's.
#pragma once

#include "ezskiros/runtime/launch_trees.hpp"
#include "ezskiros/runtime/report.hpp"
#include "ezskiros/runtime/skill_registry.hpp"

namespace ezs::runtime {

void check_description_warnings(const SkillRegistry& skills, const LaunchTrees& trees, Report& report);

}  // namespace ezs::runtime
