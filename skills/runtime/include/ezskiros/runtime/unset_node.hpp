// The node of `ezs::unset<"Key">()`, SkiROS2's BbUnsetParam. Its tick rules (docs/processors.md#unset):
//   - start: forgets what the earlier children of the enclosing compound produced under its key, so the
//     children after it do not take that value; succeeds on the same tick.
//   - it has no children and is never running, so preempting it does nothing.
#pragma once

#include <map>
#include <string>

#include "ezskiros/runtime/behaviour_node.hpp"

namespace ezs::runtime {

class UnsetNode final : public BehaviourNode {
 public:
  /// `shared`: what the compound's children produced, by name (its SkillNode's); null at a task's top level.
  UnsetNode(RunContext& run, std::string path, std::string key, std::map<std::string, std::string>* shared)
      : BehaviourNode(run, std::move(path)), key_(std::move(key)), shared_(shared) {}

 protected:
  Status on_start() override {
    if (shared_ != nullptr) shared_->erase(key_);
    return Status::running;
  }
  Status on_tick() override { return Status::success; }

 private:
  std::string key_;
  std::map<std::string, std::string>* shared_;
};

}  // namespace ezs::runtime
