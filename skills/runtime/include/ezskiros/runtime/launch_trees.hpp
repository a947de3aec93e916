// The trees of a launch, each built exactly once (docs/architecture.md#running-skills): the task file's tree and
// the tree of every compound skill the launcher knows, `expand()` or `expand(config)` with the launch's
// configuration. The launch checks read these records, and the executor runs these records: what was checked
// is what runs. Nothing is expanded again later.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <ezskiros/dsl/launch_tree.hpp>
#include <ezskiros/dsl/start_values.hpp>

#include "ezskiros/runtime/report.hpp"
#include "ezskiros/runtime/skill_registry.hpp"
#include "ezskiros/runtime/task.hpp"
#include "ezskiros/runtime/world_model.hpp"

namespace ezs::runtime {

/// The task's tree: skill nodes name registered skills; an argument `$P` is a remap of task parameter P
/// (binding_record::parent_param indexes `params`), any other argument a specify of its value as written.
struct TaskTree {
  std::string name;
  std::string file;
  std::vector<const TaskParam*> params;  // the task parameters, in file order (a remap's parent_param)
  any_tree records;
};

/// One launch trace of a tree built at start (start_values.hpp): the flags it fixed, and the tree, or why
/// expand() threw.
struct StartTrace {
  std::map<std::string, bool> flags;
  any_tree tree;
  std::string failure;
  std::vector<StartValues::element_read> element_reads;  // the parameters it read as lists of elements

  /// What a finding of this trace's says it was found with: " (traced at launch with A=true, B=false)", or empty
  /// for a trace that fixed no flag.
  [[nodiscard]] std::string traced_with() const;
};

/// A compound skill whose tree is built when it starts: how to build it, and its launch traces (what the
/// launch checks read; the executor builds the real tree at start and checks it with the same rules).
struct StartCompound {
  any_tree (*build)(const StartValues&) = nullptr;
  std::vector<StartTrace> traces;
  bool cut = false;  // more flag combinations than ontology::limits::configuration_traces
};

struct LaunchTrees {
  std::optional<TaskTree> task;
  /// Every registered compound skill's tree, by skill, except those built at start.
  std::map<const skill_info*, any_tree> compounds;
  /// The compound skills whose trees are built at start, by skill.
  std::map<const skill_info*, StartCompound> built_at_start;
  /// Whether the trees can run: no unknown skill, no cycle (the problems are in the report).
  bool runnable = true;

  [[nodiscard]] const any_tree* tree_of(const skill_info* compound) const {
    auto it = compounds.find(compound);
    return it == compounds.end() ? nullptr : &it->second;
  }
  [[nodiscard]] const StartCompound* start_of(const skill_info* compound) const {
    auto it = built_at_start.find(compound);
    return it == built_at_start.end() ? nullptr : &it->second;
  }
  /// The skills the task can run: its own, and those of every tree they reach (empty without a task).
  [[nodiscard]] std::set<const skill_info*> reached_from_task() const;
  /// Every tree a compound skill may run, as known at launch: its tree, or each trace of a tree built at
  /// start. Empty for a primitive.
  [[nodiscard]] std::vector<const any_tree*> trees_of(const skill_info* compound) const {
    if (const any_tree* t = tree_of(compound)) return {t};
    std::vector<const any_tree*> out;
    if (const StartCompound* s = start_of(compound))
      for (const StartTrace& t : s->traces) out.push_back(&t.tree);
    return out;
  }
};

/// Builds the trees of a launch. Problems of the task's structure (unknown-skill, task-cycle,
/// unknown-task-parameter, empty-processor) and of the compounds (compound-cycle) go to `report`; the
/// rules on the trees' contents are the launch checks' (task_checks.cpp).
LaunchTrees build_launch_trees(const Task* task, const SkillRegistry& skills, const LaunchConfig& config,
                               Report& report);

/// The problems of a compound skill's tree built after the compiler ran (at launch or at start): the tree
/// rules and the structure the compiler requires of `expand() const` (retry counts, latches).
Report check_built_tree(const skill_info& owner, const any_tree& tree);

/// The elements a tree built at start specifies (StartValues::elements), against the world model when it
/// starts: each exists and is of the class its child parameter needs (missing-element, element-class).
Report check_start_elements(const skill_info& owner, const any_tree& tree, const WorldModel& world);

/// The values a tree built at start is traced with at launch: each parameter's default, else empty.
std::vector<std::string> stand_in_values(const skill_info& skill);

}  // namespace ezs::runtime
