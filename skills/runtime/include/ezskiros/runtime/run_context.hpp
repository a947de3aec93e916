// What a run of a tree sees: the status of a node, the observer that receives what happens (the terminal,
// the record), the environment that advances time, and what every node of one run shares.
#pragma once

#include <string>
#include <vector>

#include "ezskiros/runtime/world_model.hpp"

namespace ezs::runtime {

enum class Status { running, success, failure };
const char* to_string(Status s);

/// One node of the tree a run executes, before it runs: the record shows nodes that never ran too.
struct TreeEntry {
  std::string path;    // "demo/sequence_star@3/pick@4/move_arm#2"
  std::string parent;  // "" for the root
  std::string kind;    // "sequence", ..., "skill"
  std::string skill;   // skill nodes: the skill's name
};

/// Receives what happens, for the terminal and for the record.
class ExecutionObserver {
 public:
  virtual ~ExecutionObserver() = default;
  /// The whole tree, once, before the first tick.
  virtual void on_tree(const std::vector<TreeEntry>& /*nodes*/) {}
  /// The nodes of a tree built when its compound starts (start_values.hpp), each time it is built: below an
  /// entry of on_tree, with the same paths each time.
  virtual void on_subtree(const std::vector<TreeEntry>& /*nodes*/) {}
  /// A node changed state: `path` is "demo/pick@4/move_arm#2", `detail` says why (a failure's reason).
  virtual void on_state(double /*time*/, const std::string& /*path*/, Status /*s*/, const std::string& /*detail*/) {}
  virtual void on_world_change(double /*time*/, const std::string& /*what*/) {}
  virtual void on_message(double /*time*/, const std::string& /*path*/, const std::string& /*text*/) {}
};

/// The robot and its surroundings as the executor sees them: time advances by ticks; perception writes the
/// state of the world into the world model before conditions are evaluated.
class Environment {
 public:
  virtual ~Environment() = default;
  virtual void advance() = 0;  // one tick of the world (the simulation steps)
  virtual double time() const = 0;
  virtual void perceive(WorldModel& world, ExecutionObserver& observer) = 0;
};

/// What every node of one run shares.
struct RunContext {
  ExecutionObserver& observer;
  const Environment& environment;
  std::string first_failure;  // the first node that failed with a reason: "path: reason"
  [[nodiscard]] double time() const { return environment.time(); }
};

}  // namespace ezs::runtime
