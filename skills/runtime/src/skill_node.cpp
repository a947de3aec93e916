#include "ezskiros/runtime/skill_node.hpp"

#include <ezskiros/dsl/condition_text.hpp>
#include <ezskiros/dsl/param_options.hpp>

#include "ezskiros/runtime/child_binding.hpp"
#include "ezskiros/runtime/condition_eval.hpp"
#include "ezskiros/runtime/primitive.hpp"

namespace ezs::runtime {

namespace {
const char* const kSetNames[3] = {"pre-condition ", "hold-condition ", "post-condition "};
}  // namespace

SkillNode::SkillNode(RunContext& run, std::string path, const skill_info& skill, WorldModel& world,
                     Environment& environment, Scope parent, const binding_record* bindings, int binding_count,
                     PrimitiveFactory implementation)
    : BehaviourNode(run, std::move(path)),
      skill_(skill),
      world_(world),
      environment_(environment),
      parent_(parent),
      bindings_(bindings),
      binding_count_(binding_count),
      implementation_(std::move(implementation)) {}

SkillNode::~SkillNode() {
  children_.clear();  // before start_records_, which a tree built at start points into
}

Binding SkillNode::from_parent() const {
  return bind_from_parent(skill_, bindings_, binding_count_,
                          {parent_.params, parent_.param_count, parent_.values, parent_.shared}, world_);
}

int SkillNode::first_false(int k) const {
  return runtime::first_false(world_, skill_.sets[k], skill_.set_sizes[k], binding_);
}

std::string SkillNode::latch_failure() const {
  const skill_info& other = latched_to_->skill_;
  Binding b = latched_to_->binding_;
  b.resize(other.param_count);
  for (std::size_t p = 0; p < other.param_count; ++p)
    if (const int own = skill_.param_index(other.params[p].name); own >= 0 && !binding_[own].empty())
      b[p] = binding_[own];
  const int i = runtime::first_false(world_, other.sets[2], other.set_sizes[2], b);
  if (i < 0) return {};
  const condition_record& c = other.sets[2][i];
  return "latched post-condition " + condition_text(c, other.params, other.param_count) + " (line " +
         std::to_string(c.at.line) + ") of '" + std::string(other.name) + "' does not hold";
}

Status SkillNode::on_start() {
  shared_.clear();
  const GroundingResult g = ground(skill_, world_, from_parent());
  if (!g.ok) return fail("cannot start: " + g.message);
  binding_ = g.binding;
  for (std::size_t i = 0; i < skill_.param_count; ++i)
    if (skill_.params[i].kind == param_kind::required && binding_[i].empty())
      return fail("required parameter '" + std::string(skill_.params[i].name) + "' has no value");
  if (const int i = first_false(0); i >= 0)
    return fail(kSetNames[0] + condition_text(skill_.sets[0][i], skill_.params, skill_.param_count) + " does not hold");
  if (latched_to_ != nullptr)
    if (const std::string why = latch_failure(); !why.empty()) return fail("cannot start: " + why);
  if (start_builder_) {
    children_.clear();  // the tree of its last run, finished
    BuiltAtStart built = start_builder_(binding_, scope());
    if (!built.root) return fail("cannot start: " + built.problem);
    start_records_ = std::move(built.records);
    add_child(std::move(built.root));
  }
  if (!implementation_ && children_.empty()) return fail("compound skill without a tree");
  set_locks(detail::state_busy);
  if (!implementation_) return Status::running;
  primitive_ = implementation_();
  context_ = std::make_unique<PrimitiveContext>(
      PrimitiveContext{world_, environment_, run_.observer, skill_, binding_, path()});
  primitive_active_ = true;
  if (primitive_->on_start(*context_) == Status::failure) {
    end_primitive();
    set_locks(detail::state_idle);
    return fail(primitive_->failure);
  }
  return Status::running;
}

Status SkillNode::on_tick() {
  if (const int i = first_false(1); i >= 0) {
    const std::string why =
        kSetNames[1] + condition_text(skill_.sets[1][i], skill_.params, skill_.param_count) + " violated";
    on_preempt(why);
    return fail("preempted: " + why);
  }
  Status s;
  if (primitive_) {
    s = primitive_->execute(*context_);
    if (s != Status::running) end_primitive();
  } else {
    s = children_.front()->tick();
  }
  if (s == Status::running) return s;
  set_locks(detail::state_idle);
  if (s == Status::failure) return fail(primitive_ ? primitive_->failure : std::string("child failed"));
  // ParamOptions.Unspecify: the value is gone before the post-conditions (~is_specified) are checked.
  for (std::size_t p = 0; p < skill_.param_count; ++p)
    if ((skill_.params[p].options & option_unspecify) != 0) binding_[p].clear();
  if (const int i = first_false(2); i >= 0)
    return fail(kSetNames[2] + condition_text(skill_.sets[2][i], skill_.params, skill_.param_count) +
                " does not hold after success");
  // What it grounded becomes available to later siblings under its parameter names.
  if (parent_.shared != nullptr)
    for (std::size_t p = 0; p < skill_.param_count; ++p)
      if (!binding_[p].empty()) (*parent_.shared)[std::string(skill_.params[p].name)] = binding_[p];
  return Status::success;
}

void SkillNode::on_preempt(const std::string& why) {
  preempt_children(0, why);
  if (primitive_active_) {
    primitive_->on_preempt(*context_);
    end_primitive();
  }
  set_locks(detail::state_idle);
}

void SkillNode::set_locks(const char* state) {
  const std::string property(detail::state_property.iri);
  for (std::size_t p = 0; p < skill_.param_count; ++p)
    if ((skill_.params[p].options & option_lock) != 0 && !binding_[p].empty())
      set_value_reported(world_, run_.observer, environment_.time(), binding_[p], property,
                         {state, "http://www.w3.org/2001/XMLSchema#string"});
}

void SkillNode::end_primitive() {
  if (!primitive_active_) return;
  primitive_active_ = false;
  primitive_->on_end(*context_);
}

}  // namespace ezs::runtime
