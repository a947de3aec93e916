// A skill node of a running tree. Its tick rules (docs/processors.md#skill):
//   - start: its parameters come from its bindings (a remap reads the parent's parameter, a specify is the
//     value written), else from the parent's parameter of the same name, else from what an earlier sibling
//     grounded under that name; the inferred ones are grounded in the world model; a required parameter
//     without a value or a pre-condition that does not hold fails it before anything moves, and so does, for a
//     latched node (ezs::latch), a post-condition of the sibling before it. A primitive's on_start runs; a
//     compound's tree starts on the same tick. A compound whose tree is built at start builds it now, from
//     these values, and checks it with the tree rules: a problem fails the node before any child starts.
//   - every tick: a hold-condition that does not hold preempts what runs below it and fails the node; else
//     the primitive's execute (or the compound's tree) is ticked once.
//   - success: the post-conditions must hold, else failure; the parameters it grounded become available to
//     its later siblings by name.
//   - preempt: the compound's tree is preempted, or the primitive gets on_preempt, then on_end.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>

#include <ezskiros/dsl/launch_tree.hpp>

#include "ezskiros/runtime/behaviour_node.hpp"
#include "ezskiros/runtime/primitive.hpp"

namespace ezs::runtime {

/// Where a skill node's parameters come from: the skill (or task) whose tree holds the node.
struct Scope {
  const param_record* params = nullptr;  // the parent's parameters, for passing by name
  std::size_t param_count = 0;
  const Binding* values = nullptr;                       // their values, once the parent started
  std::map<std::string, std::string>* shared = nullptr;  // what earlier children grounded, by name (compounds)
};

class SkillNode;

/// A compound's tree built when it starts (start_values.hpp): its records, the running tree over them, or why
/// it cannot run.
struct BuiltAtStart {
  std::unique_ptr<any_tree> records;
  std::unique_ptr<BehaviourNode> root;
  std::string problem;
};
/// Builds a compound's tree from its values when it starts, in the scope of its own tree.
using StartBuilder = std::function<BuiltAtStart(const Binding& values, Scope scope)>;

class SkillNode final : public BehaviourNode {
 public:
  SkillNode(RunContext& run, std::string path, const skill_info& skill, WorldModel& world, Environment& environment,
            Scope parent, const binding_record* bindings, int binding_count, PrimitiveFactory implementation);
  ~SkillNode() override;

  /// The scope of the compound's own tree.
  [[nodiscard]] Scope scope() { return {skill_.params, skill_.param_count, &binding_, &shared_}; }
  [[nodiscard]] const skill_info& skill() const { return skill_; }
  /// ezs::latch: `previous`'s post-conditions are pre-conditions of this node too, read with this node's
  /// parameter of the same name where it has one, else with `previous`'s value.
  void latch_to(const SkillNode* previous) { latched_to_ = previous; }
  /// A compound whose tree is built when it starts: `build` makes it, each time the node starts, from the
  /// values the node has then (after grounding and its pre-conditions).
  void build_on_start(StartBuilder build) { start_builder_ = std::move(build); }

 protected:
  Status on_start() override;
  Status on_tick() override;
  void on_preempt(const std::string& why) override;

 private:
  const skill_info& skill_;
  WorldModel& world_;
  Environment& environment_;
  Scope parent_;
  const binding_record* bindings_;
  int binding_count_;
  PrimitiveFactory implementation_;  // empty for a compound

  Binding binding_;
  std::map<std::string, std::string> shared_;
  std::unique_ptr<Primitive> primitive_;
  std::unique_ptr<PrimitiveContext> context_;
  bool primitive_active_ = false;  // between on_start and on_end
  const SkillNode* latched_to_ = nullptr;
  StartBuilder start_builder_;
  std::unique_ptr<any_tree> start_records_;  // what the running tree built at start points into

  Binding from_parent() const;
  void end_primitive();
  /// ParamOptions.Lock: writes skiros:StateProperty `state` on every locked parameter's element.
  void set_locks(const char* state);
  /// The first condition of set `k` that does not hold, or -1.
  int first_false(int k) const;
  /// Why the latched sibling's post-conditions do not hold, or empty.
  std::string latch_failure() const;
};

}  // namespace ezs::runtime
