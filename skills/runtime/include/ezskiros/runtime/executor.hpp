// The skill manager: runs a launch's task tree (launch_trees.hpp), the same records the launch checks read.
// The whole running tree is built before the first tick, from the task's tree and each compound skill's
// tree as built at launch; nothing is expanded again. Processors follow SkiROS2's tick rules
// (processors.hpp), skill nodes ground, check and run their skills (skill_node.hpp). World-model changes of
// a primitive are applied in one step, so a failed or preempted skill never leaves them half-done.
#pragma once

#include <atomic>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ezskiros/runtime/behaviour_node.hpp"
#include "ezskiros/runtime/launch_trees.hpp"
#include "ezskiros/runtime/primitive.hpp"
#include "ezskiros/runtime/world_model.hpp"

namespace ezs::runtime {

struct ExecutionResult {
  Status status = Status::failure;
  std::string failure;     // the first failure's node and reason
  bool preempted = false;  // stopped from outside (Executor::request_stop): every running node was preempted
  double time = 0;
};

class Executor {
 public:
  Executor(std::map<std::string, PrimitiveFactory> primitives, WorldModel& world, Environment& environment,
           ExecutionObserver& observer);
  ~Executor();

  /// Runs the task of `trees` to completion (or `max_seconds` of environment time: then a failure). Trees that
  /// are not runnable, or a primitive skill without an implementation, fail before the first tick.
  ExecutionResult run(const LaunchTrees& trees, double max_seconds = 600);

  /// Asks a running task to stop: at the start of the next tick every running node is preempted (children
  /// first; a primitive gets on_preempt, then on_end) and run() returns with `preempted` set. Safe to call
  /// from another thread or a signal handler (it only stores to a lock-free atomic).
  void request_stop() noexcept { stop_requested_.store(true, std::memory_order_relaxed); }

 private:
  class Builder;
  std::map<std::string, PrimitiveFactory> primitives_;
  WorldModel& world_;
  Environment& env_;
  ExecutionObserver& observer_;
  std::atomic<bool> stop_requested_{false};
};

}  // namespace ezs::runtime
