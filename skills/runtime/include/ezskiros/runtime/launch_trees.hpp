// The trees of a launch, each built exactly once (docs/architecture.md#running-skills): the task file's tree and
// the tree of every compound skill the launcher knows, `expand()` or `expand(config)` with the launch's
// configuration. The launch checks read these records, and the executor runs these records: what was checked
// is what runs. Nothing is expanded again later.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <ezskiros/dsl/launch_tree.hpp>

#include "ezskiros/runtime/report.hpp"
#include "ezskiros/runtime/skill_registry.hpp"
#include "ezskiros/runtime/task.hpp"

namespace ezs::runtime {

/// The task's tree: skill nodes name registered skills; an argument `$P` is a remap of task parameter P
/// (binding_record::parent_param indexes `params`), any other argument a specify of its value as written.
struct TaskTree {
  std::string name;
  std::string file;
  std::vector<const TaskParam*> params;  // the task parameters, in file order (a remap's parent_param)
  any_tree records;
};

struct LaunchTrees {
  std::optional<TaskTree> task;
  /// Every registered compound skill's tree, by skill.
  std::map<const skill_info*, any_tree> compounds;
  /// Whether the trees can run: no unknown skill, no cycle (the problems are in the report).
  bool runnable = true;

  [[nodiscard]] const any_tree* tree_of(const skill_info* compound) const {
    auto it = compounds.find(compound);
    return it == compounds.end() ? nullptr : &it->second;
  }
};

/// Builds the trees of a launch. Problems of the task's structure (unknown-skill, task-cycle,
/// unknown-task-parameter, empty-processor) and of the compounds (compound-cycle) go to `report`; the
/// rules on the trees' contents are the launch checks' (task_checks.cpp).
LaunchTrees build_launch_trees(const Task* task, const SkillRegistry& skills, const LaunchConfig& config,
                               Report& report);

}  // namespace ezs::runtime
