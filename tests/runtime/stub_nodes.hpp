// Stub children for the processors' unit tests (as BehaviorTree.CPP tests its controls with dummy nodes): a
// node that succeeds, fails or runs for N ticks, a condition whose truth the test flips, and a log of every
// start, tick and preemption, in order.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ezskiros/runtime/behaviour_node.hpp"
#include "ezskiros/runtime/processors.hpp"

namespace ezs_test {

using ezs::runtime::BehaviourNode;
using ezs::runtime::RunContext;
using ezs::runtime::Status;

/// A clock that advances one tick at a time, and an observer that keeps the state changes.
struct FakeEnvironment : ezs::runtime::Environment {
  double t = 0;
  void advance() override { t += 1; }
  double time() const override { return t; }
  void perceive(ezs::runtime::WorldModel&, ezs::runtime::ExecutionObserver&) override {}
};
struct StateLog : ezs::runtime::ExecutionObserver {
  std::vector<std::string> states;    // "path:status"
  std::vector<std::string> messages;  // "path:text"
  void on_state(double, const std::string& path, Status s, const std::string&) override {
    states.push_back(path + ":" + ezs::runtime::to_string(s));
  }
  void on_message(double, const std::string& path, const std::string& text) override {
    messages.push_back(path + ":" + text);
  }
};

/// Runs for `ticks` ticks (0: finishes on its first), then ends with `result`. `truth`, if set, overrides
/// the result on every tick: a condition check whose truth the test changes.
class StubNode final : public BehaviourNode {
 public:
  StubNode(RunContext& run, std::string name, std::vector<std::string>& log, int ticks, Status result,
           const bool* truth = nullptr)
      : BehaviourNode(run, std::move(name)), log_(log), ticks_(ticks), result_(result), truth_(truth) {}
  int starts = 0, ticks = 0, preempts = 0;

 protected:
  Status on_start() override {
    ++starts;
    left_ = ticks_;
    log_.push_back(path() + ".start");
    return Status::running;
  }
  Status on_tick() override {
    ++ticks;
    log_.push_back(path() + ".tick");
    if (truth_ != nullptr) return *truth_ ? Status::success : Status::failure;
    if (left_-- > 0) return Status::running;
    return result_;
  }
  void on_preempt(const std::string&) override {
    ++preempts;
    log_.push_back(path() + ".preempt");
  }

 private:
  std::vector<std::string>& log_;
  int ticks_;
  int left_ = 0;
  Status result_;
  const bool* truth_;
};

/// A processor of kind `k` over stub children, and the context they share.
struct Fixture {
  FakeEnvironment env;
  StateLog observer;
  RunContext run{observer, env, {}};
  std::vector<std::string> log;
  std::unique_ptr<BehaviourNode> root;
  std::vector<StubNode*> kids;

  explicit Fixture(ezs::node_kind k, int retries = 0) : root(ezs::runtime::make_processor(k, retries, run, "p")) {}
  StubNode& add(const std::string& name, int ticks, Status result, const bool* truth = nullptr) {
    auto c = std::make_unique<StubNode>(run, name, log, ticks, result, truth);
    kids.push_back(c.get());
    root->add_child(std::move(c));
    return *kids.back();
  }
  /// Ticks until the root finishes or `max` ticks have passed; the number of ticks.
  int run_to_end(int max = 100) {
    for (int i = 1; i <= max; ++i)
      if (root->tick() != Status::running) return i;
    return max;
  }
};

}  // namespace ezs_test
