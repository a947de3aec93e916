// The skill manager: runs a task (or a skill) as a behaviour tree. A skill node grounds its inferred
// parameters, checks its pre-conditions before it starts, its hold conditions on every tick (a violation
// preempts it) and its post-conditions after success; compound skills tick their trees, primitives their
// implementation. Parameters pass to children by name and remap. World-model changes of a primitive are
// applied in one step, so a failed or preempted skill never leaves them half-done.
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <ezskiros/dsl/tree.hpp>

#include "ezskiros/runtime/condition_eval.hpp"
#include "ezskiros/runtime/grounding.hpp"
#include "ezskiros/runtime/skill_registry.hpp"
#include "ezskiros/runtime/task.hpp"
#include "ezskiros/runtime/world_model.hpp"

namespace ezs::runtime {

enum class Status { running, success, failure };
const char* to_string(Status s);

/// Receives what happens, for the terminal and for the record.
class ExecutionObserver {
 public:
  virtual ~ExecutionObserver() = default;
  /// A node changed state: `path` is "demo/pick/move_arm#2", `detail` says why (a failure's reason).
  virtual void on_state(double /*time*/, const std::string& /*path*/, Status /*s*/, const std::string& /*detail*/) {}
  virtual void on_world_change(double /*time*/, const std::string& /*what*/) {}
  virtual void on_message(double /*time*/, const std::string& /*path*/, const std::string& /*text*/) {}
};

/// The robot and its surroundings as the executor sees them: time advances by ticks; perception writes the
/// state of the world into the world model before conditions are evaluated.
class Environment {
 public:
  virtual ~Environment() = default;
  virtual void advance() = 0;        // one tick of the world (the simulation steps)
  virtual double time() const = 0;
  virtual void perceive(WorldModel& world, ExecutionObserver& observer) = 0;
};

/// What a primitive sees: its parameters bound to elements, the world model, the environment.
struct PrimitiveContext {
  WorldModel& world;
  Environment& environment;
  ExecutionObserver& observer;
  const skill_info& skill;
  const Binding& params;  // by parameter index: element IRIs, literal text, term IRIs
  std::string path;
  /// The value of the parameter called `name` ("" if unbound).
  [[nodiscard]] const std::string& param(std::string_view name) const;
  /// Applies world-model changes in one step and reports them.
  void relate(const std::string& s, const std::string& p, const std::string& o) const;
  void unrelate(const std::string& s, const std::string& p, const std::string& o) const;
  void set_value(const std::string& id, const std::string& p, const Literal& v) const;
};

class Primitive {
 public:
  virtual ~Primitive() = default;
  virtual Status on_start(PrimitiveContext&) { return Status::running; }
  virtual Status execute(PrimitiveContext&) = 0;
  virtual void on_preempt(PrimitiveContext&) {}
  virtual void on_end(PrimitiveContext&) {}
  /// Why it failed, when it did.
  std::string failure;
};

using PrimitiveFactory = std::function<std::unique_ptr<Primitive>()>;

struct ExecutionResult {
  Status status = Status::failure;
  std::string failure;     // the first failure's node and reason
  bool preempted = false;  // stopped from outside (Executor::request_stop): every running node was preempted
  double time = 0;
};

class Executor {
 public:
  Executor(const SkillRegistry& skills, std::map<std::string, PrimitiveFactory> primitives, WorldModel& world,
           Environment& environment, ExecutionObserver& observer);
  ~Executor();

  /// Runs the task to completion (or `max_seconds` of environment time: then a failure).
  ExecutionResult run(const Task& task, double max_seconds = 600);

  /// Asks a running task to stop: at the start of the next tick every running node is preempted (children
  /// first; a primitive gets on_preempt, then on_end) and run() returns with `preempted` set. Safe to call
  /// from another thread or a signal handler (it only stores to a lock-free atomic).
  void request_stop() noexcept { stop_requested_.store(true, std::memory_order_relaxed); }

 private:
  struct Node;
  const SkillRegistry& skills_;
  std::map<std::string, PrimitiveFactory> primitives_;
  WorldModel& world_;
  Environment& env_;
  ExecutionObserver& observer_;
  std::string first_failure_;  // the first node that failed with a reason, and the reason
  std::atomic<bool> stop_requested_{false};

  std::unique_ptr<Node> build_task_node(const Task& task, const TaskNode& n, const std::string& path);
  Status tick(Node& n);
  Status tick_skill(Node& n);
  Status tick_processor(Node& n);
  void preempt(Node& n, const std::string& why);
  void set_state(Node& n, Status s, const std::string& detail = {});
};

}  // namespace ezs::runtime
