// The launch-time residual checks (docs/architecture.md#checks), in one pass before anything moves: drift between the
// compiled and the loaded ontology, scene typing, task files and configuration-dependent trees, with the
// rules the compiler runs. Every problem is reported, not just the first.
#pragma once

#include <cstdint>
#include <string>

#include <ezskiros/onto/digest.hpp>

#include "ezskiros/runtime/condition_eval.hpp"
#include "ezskiros/runtime/launch_trees.hpp"
#include "ezskiros/runtime/report.hpp"
#include "ezskiros/runtime/skill_registry.hpp"
#include "ezskiros/runtime/task.hpp"
#include "ezskiros/runtime/world_model.hpp"

namespace ezs::runtime {

/// The ontology the skills were compiled against (from the generated digest header).
struct CompiledOntology {
  std::uint64_t fingerprint = 0;
  const entity_digest* digest = nullptr;
  std::size_t size = 0;
};

struct LaunchInputs {
  const SkillRegistry* skills = nullptr;
  CompiledOntology compiled;
  const ontology::OntologyModel* loaded = nullptr;  // the ontology files plus the scene's own schema
  const WorldModel* scene = nullptr;
  std::string scene_file;
  const Task* task = nullptr;  // optional
  LaunchConfig config;
};

/// A skill the task starts, as the launch followed the task's state (task_state_checks.cpp).
struct StartedSkill {
  const skill_info* skill = nullptr;
  Binding known;    // the values the launch knows its parameters to have; "" for one grounded as it starts
  int line = 0;     // the task node it starts under, in the task file
  std::string who;  // "skill 'pick_and_place', its child 'place' (line 12)", as the findings name it
};

/// Each skill of the task and, where the launch knows a compound's one tree, each skill of that tree, in the order
/// the task first starts them: each skill on the same known values once, where it first starts, and at most
/// ontology::limits::started_skills of them.
struct StartedSkills {
  std::vector<StartedSkill> skills;
  bool cut = false;  // there were more: the rest are not kept
};

/// The report of a launch, its trees as checked (what the executor runs), and the skills the task starts.
struct CheckedLaunch {
  Report report;
  LaunchTrees trees;
  StartedSkills started;
};

/// Builds the launch's trees once (launch_trees.hpp) and runs every check on them and on the inputs.
CheckedLaunch check_launch_trees(const LaunchInputs& in);
/// The report of check_launch_trees.
Report check_launch(const LaunchInputs& in);

// The parts, each appending to the report.
void check_drift(const LaunchInputs& in, Report& report);
void check_scene(const WorldModel& scene, const std::string& file, Report& report);
/// Values the simulation needs sound: finite, positive sizes and weights, unit orientations, known shapes,
/// one container per element and no containment cycle (scene_value_checks.cpp).
void check_scene_values(const WorldModel& scene, const std::string& file, Report& report);
/// A task needs an arm to run with.
void check_runnable(const WorldModel& scene, const std::string& file, Report& report);
/// `started`, where given: the skills the task starts (CheckedLaunch::started).
void check_task(const LaunchInputs& in, const LaunchTrees& trees, Report& report, StartedSkills* started = nullptr);
void check_configured_trees(const LaunchInputs& in, const LaunchTrees& trees, Report& report);
/// The launch traces of trees built at start (start_tree_checks.cpp).
void check_start_trees(const LaunchTrees& trees, Report& report);
/// Every primitive the task can reach has an implementation in this program (SkillRegistry's `implemented`).
void check_implementations(const LaunchInputs& in, const LaunchTrees& trees, Report& report);

/// The name among `candidates` closest to `name` (for did-you-mean), or empty.
std::string closest_name(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace ezs::runtime
