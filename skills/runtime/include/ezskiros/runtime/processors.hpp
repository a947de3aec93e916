// SkiROS2's processors, one class each, with their tick rules (docs/processors.md has them with examples).
// "Ticking" a child that has finished starts it again (behaviour_node.hpp). Where a processor stops ticking a
// child that is still running, it preempts it (SkiROS2's stopAll).
#pragma once

#include <memory>
#include <vector>

#include <ezskiros/dsl/tree.hpp>

#include "ezskiros/runtime/behaviour_node.hpp"

namespace ezs::runtime {

/// `sequence` (SkiROS2 Serial, `->`), reactive: every tick starts from the first child, so a child that
/// succeeded earlier (a condition check) is ticked again. A child that does not succeed ends the tick with
/// its status; running children after it are preempted. Success when every child succeeds in one tick.
class Sequence final : public BehaviourNode {
 public:
  using BehaviourNode::BehaviourNode;

 protected:
  Status on_tick() override;
};

/// `sequence_star` (SerialStar, `->*`), with memory: the children that succeeded are not ticked again until
/// the node starts again; the tick resumes at the running child. Failure at the first child that fails;
/// success when the last child succeeds. The memory is reset whenever the node (re)starts.
class SequenceStar final : public BehaviourNode {
 public:
  using BehaviourNode::BehaviourNode;

 protected:
  Status on_start() override;
  Status on_tick() override;

 private:
  std::size_t index_ = 0;
};

/// `selector` (Selector, `?`), reactive: every tick starts from the first child; the first child that
/// succeeds or runs ends the tick with its status, and running children after it are preempted. Failure
/// when every child fails in one tick.
class Selector final : public BehaviourNode {
 public:
  using BehaviourNode::BehaviourNode;

 protected:
  Status on_tick() override;
};

/// `selector_star` (SelectorStar, `?*`), with memory: the children that failed are not ticked again until
/// the node starts again; otherwise as `selector`.
class SelectorStar final : public BehaviourNode {
 public:
  using BehaviourNode::BehaviourNode;

 protected:
  Status on_start() override;
  Status on_tick() override;

 private:
  std::size_t index_ = 0;
};

/// `parallel_ff` (ParallelFf, parallel first fail): every tick ticks every child that has not succeeded yet
/// in this run, in order. The first failure preempts the running children and fails the node; success when
/// every child has succeeded. A child that succeeded is not started again (as BehaviorTree.CPP's parallel
/// nodes remember completed children) until the node starts again.
class ParallelFf final : public BehaviourNode {
 public:
  using BehaviourNode::BehaviourNode;

 protected:
  Status on_start() override;
  Status on_tick() override;

 private:
  std::vector<bool> succeeded_;
};

/// `parallel_fs` (ParallelFs, parallel first stop): every tick ticks every child, in order; the first child
/// that finishes (success or failure) preempts the others and ends the node with its status. No children:
/// success (nothing to wait for).
class ParallelFs final : public BehaviourNode {
 public:
  using BehaviourNode::BehaviourNode;

 protected:
  Status on_tick() override;
};

/// `retry_on_fail n` (RetryOnFail(n)): its children as `sequence_star`; when one fails, all start again on
/// the next tick, up to n times (n + 1 attempts in all); the failure after the last retry fails the node.
/// Every retry is reported as a message. n is 0..1000 (SkiROS2's -1, forever, is refused: a task that can
/// never end is not one to check).
class RetryOnFail final : public BehaviourNode {
 public:
  RetryOnFail(RunContext& run, std::string path, int retries)
      : BehaviourNode(run, std::move(path)), retries_(retries) {}

 protected:
  Status on_start() override;
  Status on_tick() override;

 private:
  int retries_;
  int failures_ = 0;
  std::size_t index_ = 0;
};

/// `no_fail` (NoFail): its children as `sequence_star`; a failure is reported as success.
class NoFail final : public BehaviourNode {
 public:
  using BehaviourNode::BehaviourNode;

 protected:
  Status on_start() override;
  Status on_tick() override;

 private:
  std::size_t index_ = 0;
};

/// The processor of kind `k` (not node_kind::skill).
std::unique_ptr<BehaviourNode> make_processor(node_kind k, int retries, RunContext& run, std::string path);

/// Ticks `children` from `index` on as SkiROS2's SerialStar does: returns the first status that is not
/// success, advancing `index` past each child that succeeds; success (and index back at 0) after the last.
Status tick_in_order(std::vector<std::unique_ptr<BehaviourNode>>& children, std::size_t& index);

}  // namespace ezs::runtime
