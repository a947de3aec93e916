// One node of a running tree, as BehaviorTree.CPP's TreeNode: its parent ticks it and reads its status; a
// parent that stops ticking a running child preempts it. The processors (processors.hpp) and the skill node
// (skill_node.hpp) are its kinds; each documents its own tick rules.
//
// Rules every node follows (docs/processors.md):
//   - tick() on an idle node starts it (on_start) and ticks it once; on a running node it ticks it once.
//   - tick() on a node that has finished (success or failure) starts it again: SkiROS2 restarts the finished
//     skills a processor visits again.
//   - preempt() on a running node preempts its running children first (last started first), then the node
//     itself (a primitive's on_preempt, then its on_end); the node ends in failure. On an idle or finished
//     node it does nothing.
//   - A node reports to the observer that it runs when it starts, and then each change of its status, at the
//     end of the tick that changed it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ezskiros/runtime/run_context.hpp"

namespace ezs::runtime {

class BehaviourNode {
 public:
  BehaviourNode(RunContext& run, std::string path) : run_(run), path_(std::move(path)) {}
  virtual ~BehaviourNode() = default;
  BehaviourNode(const BehaviourNode&) = delete;
  BehaviourNode& operator=(const BehaviourNode&) = delete;

  /// Ticks the node once (starting it, or starting it again, first).
  Status tick();
  /// Stops the node if it is running: running children first, then the node; it ends in failure.
  void preempt(const std::string& why);

  [[nodiscard]] bool idle() const { return phase_ == phase::idle; }
  [[nodiscard]] bool running() const { return phase_ == phase::running; }
  [[nodiscard]] Status status() const { return status_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::vector<std::unique_ptr<BehaviourNode>>& children() const { return children_; }
  void add_child(std::unique_ptr<BehaviourNode> c) { children_.push_back(std::move(c)); }

 protected:
  /// Called when the node starts (or starts again): forget what the last run remembered. Returning
  /// failure ends the run at once (a skill whose pre-conditions do not hold).
  virtual Status on_start() { return Status::running; }
  /// One tick of a started node.
  virtual Status on_tick() = 0;
  /// The node's own part of a preemption, after its children were preempted.
  virtual void on_preempt(const std::string& /*why*/) {}

  /// Ends this tick in failure, with a reason for the observer and the run's first failure.
  Status fail(std::string why);
  /// Preempts the running children from index `from` on (SkiROS2's stopAll).
  void preempt_children(std::size_t from, const std::string& why);
  void message(const std::string& text);

  RunContext& run_;
  std::vector<std::unique_ptr<BehaviourNode>> children_;

 private:
  enum class phase : unsigned char { idle, running, finished };
  std::string path_;
  phase phase_ = phase::idle;
  Status status_ = Status::running;
  bool announced_ = false;
  Status announced_status_ = Status::running;
  std::string detail_;

  void announce(Status s);
};

}  // namespace ezs::runtime
