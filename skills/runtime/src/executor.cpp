#include "ezskiros/runtime/executor.hpp"

#include <sstream>

namespace ezs::runtime {

const char* to_string(Status s) {
  switch (s) {
    case Status::running: return "running";
    case Status::success: return "success";
    case Status::failure: return "failure";
  }
  return "?";
}

namespace {
const std::string kEmpty;
std::string literal_text(const literal_value& v) {
  switch (v.kind) {
    case value_kind::boolean: return v.boolean ? "true" : "false";
    case value_kind::number:
    case value_kind::integer: {
      std::ostringstream s;
      s << v.number;
      return s.str();
    }
    default: return std::string(v.text);
  }
}
}  // namespace

const std::string& PrimitiveContext::param(std::string_view name) const {
  const int i = skill.param_index(name);
  return i >= 0 && static_cast<std::size_t>(i) < params.size() ? params[static_cast<std::size_t>(i)] : kEmpty;
}
void PrimitiveContext::relate(const std::string& s, const std::string& p, const std::string& o) const {
  if (world.relate(s, p, o)) observer.on_world_change(environment.time(), "+ " + world.curie(s) + " " + world.curie(p) + " " + world.curie(o));
}
void PrimitiveContext::unrelate(const std::string& s, const std::string& p, const std::string& o) const {
  if (world.unrelate(s, p, o)) observer.on_world_change(environment.time(), "- " + world.curie(s) + " " + world.curie(p) + " " + world.curie(o));
}
void PrimitiveContext::set_value(const std::string& id, const std::string& p, const Literal& v) const {
  if (world.set_value(id, p, v)) observer.on_world_change(environment.time(), "= " + world.curie(id) + " " + world.curie(p) + " \"" + v.lexical + "\"");
}

/// One node of the running tree.
struct Executor::Node {
  node_kind kind = node_kind::sequence;
  int retries = 0;
  int attempts = 0;
  std::string path;
  Status state = Status::running;
  bool started = false;
  bool finished = false;
  bool announced = false;
  std::vector<std::unique_ptr<Node>> children;
  std::size_t current = 0;
  std::function<std::unique_ptr<Node>()> rebuild;  // for retry_on_fail

  // Skill nodes.
  const skill_info* skill = nullptr;
  Binding binding;
  std::function<Binding()> resolve;           // the parameters from the parent, when the node starts
  std::function<void(const Node&)> write_back;  // its parameters to the parent, after success
  std::map<std::string, std::string> shared;  // compound: values its children ground, by name
  std::unique_ptr<Primitive> primitive;
  std::unique_ptr<PrimitiveContext> context;
};

Executor::Executor(const SkillRegistry& skills, std::map<std::string, PrimitiveFactory> primitives, WorldModel& world,
                   Environment& environment, ExecutionObserver& observer)
    : skills_(skills), primitives_(std::move(primitives)), world_(world), env_(environment), observer_(observer) {}

Executor::~Executor() = default;

void Executor::set_state(Node& n, Status s, const std::string& detail) {
  if (s == Status::failure && !detail.empty() && first_failure_.empty()) first_failure_ = n.path + ": " + detail;
  if (n.announced && n.state == s) return;
  n.announced = true;
  n.state = s;
  observer_.on_state(env_.time(), n.path, s, detail);
}

namespace {
/// A child's parameter values from its parent: bindings first, then the parent's parameter of the same name,
/// then what an earlier sibling grounded under that name.
Binding child_binding(const WorldModel& world, const skill_info& child, const binding_record* bindings, int count,
                      const skill_info* parent, const Binding& parent_values, const std::map<std::string, std::string>& shared) {
  Binding b(child.param_count);
  for (std::size_t p = 0; p < child.param_count; ++p) {
    const std::string_view name = child.params[p].name;
    const binding_record* rec = nullptr;
    for (int i = 0; i < count; ++i)
      if (bindings[i].child_param == name) rec = &bindings[i];
    if (rec != nullptr) {
      switch (rec->kind) {
        case binding_kind::remap:
        case binding_kind::specify_param:
          if (rec->parent_param >= 0 && static_cast<std::size_t>(rec->parent_param) < parent_values.size())
            b[p] = parent_values[static_cast<std::size_t>(rec->parent_param)];
          break;
        case binding_kind::specify_element: b[p] = world.expand(std::string(rec->element)); break;
        case binding_kind::specify_term: b[p] = rec->term != nullptr ? std::string(rec->term->iri) : world.expand(std::string(rec->element)); break;
        case binding_kind::specify_literal: b[p] = rec->element.empty() ? literal_text(rec->value) : std::string(rec->element); break;
      }
      continue;
    }
    if (parent != nullptr) {
      const int same = parent->param_index(name);
      if (same >= 0 && static_cast<std::size_t>(same) < parent_values.size() && !parent_values[static_cast<std::size_t>(same)].empty()) {
        b[p] = parent_values[static_cast<std::size_t>(same)];
        continue;
      }
    }
    if (auto it = shared.find(std::string(name)); it != shared.end()) b[p] = it->second;
  }
  return b;
}
}  // namespace

std::unique_ptr<Executor::Node> Executor::build_task_node(const Task& task, const TaskNode& tn, const std::string& path) {
  auto n = std::make_unique<Node>();
  n->kind = tn.kind;
  n->retries = tn.retries;
  n->path = path + "/" + (tn.kind == node_kind::skill ? tn.skill : std::string(processor_name(tn.kind))) + "@" + std::to_string(tn.line);
  if (tn.kind == node_kind::skill) {
    const RegisteredSkill* rs = skills_.find(tn.skill);
    n->skill = rs != nullptr ? rs->info : nullptr;
    n->resolve = [this, &task, &tn, s = n->skill] {
      Binding b(s->param_count);
      for (const auto& a : tn.args) {
        const int p = s->param_index(a.name);
        if (p < 0) continue;
        std::string v = a.value;
        if (!v.empty() && v[0] == '$')
          for (const auto& tp : task.params)
            if ("$" + tp.name == v) v = tp.value;
        const param_type t = s->params[static_cast<std::size_t>(p)].type;
        b[static_cast<std::size_t>(p)] = t == param_type::literal ? v : world_.expand(v);
      }
      return b;
    };
  }
  for (const auto& c : tn.children) n->children.push_back(build_task_node(task, c, n->path));
  n->rebuild = [this, &task, &tn, path] { return build_task_node(task, tn, path); };
  return n;
}

ExecutionResult Executor::run(const Task& task, double max_seconds) {
  auto root = build_task_node(task, task.root, task.name);
  ExecutionResult r;
  const double end = env_.time() + max_seconds;
  observer_.on_message(env_.time(), task.name, "task '" + task.name + "' starts");
  Status s = Status::running;
  while (s == Status::running) {
    if (stop_requested_.load(std::memory_order_relaxed)) {
      preempt(*root, "stopped from outside");
      s = Status::failure;
      r.preempted = true;
      r.failure = "the task was stopped from outside";
      observer_.on_message(env_.time(), task.name, "task '" + task.name + "' preempted");
      break;
    }
    env_.perceive(world_, observer_);
    s = tick(*root);
    if (s != Status::running) break;
    env_.advance();
    if (env_.time() > end) {
      preempt(*root, "out of time");
      s = Status::failure;
      r.failure = "the task did not finish within " + std::to_string(max_seconds) + " s";
    }
  }
  r.status = s;
  r.time = env_.time();
  if (r.failure.empty()) r.failure = first_failure_;
  return r;
}

Status Executor::tick(Node& n) {
  if (n.finished) return n.state;
  const Status s = n.kind == node_kind::skill ? tick_skill(n) : tick_processor(n);
  if (s != Status::running) n.finished = true;
  return s;
}

Status Executor::tick_skill(Node& n) {
  auto fail = [&](const std::string& why) {
    set_state(n, Status::failure, why);
    return Status::failure;
  };
  if (n.skill == nullptr) return fail("unknown skill");
  const skill_info& s = *n.skill;
  if (!n.started) {
    n.started = true;
    set_state(n, Status::running);
    const GroundingResult g = ground(s, world_, n.resolve());
    if (!g.ok) return fail("cannot start: " + g.message);
    n.binding = g.binding;
    for (std::size_t i = 0; i < s.param_count; ++i)
      if (s.params[i].kind == param_kind::required && n.binding[i].empty())
        return fail("required parameter '" + std::string(s.params[i].name) + "' has no value");
    for (std::size_t i = 0; i < s.set_sizes[0]; ++i) {
      if (evaluate(world_, s.sets[0], i, n.binding) == Truth::no)
        return fail("pre-condition " + condition_text(s.sets[0][i], s.params, s.param_count) + " does not hold");
      if (s.sets[0][i].kind == condition_kind::any_of) i += s.sets[0][i].alternatives;
    }
    const RegisteredSkill* rs = skills_.find(s.name);
    if (rs != nullptr && rs->compound) {
      const any_tree t = rs->tree(LaunchConfig{});
      // The compound's tree: its skill nodes bind from this node's values when they start.
      std::function<std::unique_ptr<Node>(int)> build = [&, tree = std::make_shared<any_tree>(t)](int i) -> std::unique_ptr<Node> {
        const node_record& rec = tree->nodes[static_cast<std::size_t>(i)];
        auto c = std::make_unique<Node>();
        c->kind = rec.kind;
        c->retries = rec.retries;
        if (rec.kind == node_kind::skill) {
          c->skill = rec.skill;
          c->path = n.path + "/" + std::string(rec.skill->name) + "#" + std::to_string(i);
          Node* parent = &n;
          c->resolve = [this, parent, tree, i] {
            const node_record& r = tree->nodes[static_cast<std::size_t>(i)];
            return child_binding(world_, *r.skill, tree->bindings.data() + r.first_binding, r.binding_count, parent->skill,
                                 parent->binding, parent->shared);
          };
          c->write_back = [parent](const Node& done) {
            // What the child grounded becomes available to later siblings under the child's parameter names.
            for (std::size_t p = 0; p < done.skill->param_count; ++p)
              if (!done.binding[p].empty()) parent->shared[std::string(done.skill->params[p].name)] = done.binding[p];
          };
        } else {
          c->path = n.path + "/" + processor_name(rec.kind) + "#" + std::to_string(i);
        }
        for (int ch = rec.first_child; ch >= 0; ch = tree->nodes[static_cast<std::size_t>(ch)].next_sibling) c->children.push_back(build(ch));
        return c;
      };
      n.children.push_back(build(0));
    } else {
      auto f = primitives_.find(std::string(s.name));
      if (f == primitives_.end()) return fail("no implementation of primitive '" + std::string(s.name) + "'");
      n.primitive = f->second();
      n.context = std::make_unique<PrimitiveContext>(PrimitiveContext{world_, env_, observer_, s, n.binding, n.path});
      const Status st = n.primitive->on_start(*n.context);
      if (st == Status::failure) return fail(n.primitive->failure);
    }
  }
  // Hold conditions, on every tick: a violation preempts the skill.
  for (std::size_t i = 0; i < s.set_sizes[1]; ++i) {
    if (evaluate(world_, s.sets[1], i, n.binding) == Truth::no) {
      const std::string why = "hold-condition " + condition_text(s.sets[1][i], s.params, s.param_count) + " violated";
      preempt(n, why);
      return fail("preempted: " + why);
    }
    if (s.sets[1][i].kind == condition_kind::any_of) i += s.sets[1][i].alternatives;
  }
  Status st;
  if (n.primitive) {
    st = n.primitive->execute(*n.context);
    if (st != Status::running) n.primitive->on_end(*n.context);
    if (st == Status::failure) return fail(n.primitive->failure);
  } else {
    st = tick(*n.children.front());
    if (st == Status::failure) return fail("child failed");
  }
  if (st == Status::running) return st;
  for (std::size_t i = 0; i < s.set_sizes[2]; ++i) {
    if (evaluate(world_, s.sets[2], i, n.binding) == Truth::no)
      return fail("post-condition " + condition_text(s.sets[2][i], s.params, s.param_count) + " does not hold after success");
    if (s.sets[2][i].kind == condition_kind::any_of) i += s.sets[2][i].alternatives;
  }
  if (n.write_back) n.write_back(n);
  set_state(n, Status::success);
  return Status::success;
}

Status Executor::tick_processor(Node& n) {
  if (!n.started) {
    n.started = true;
    set_state(n, Status::running);
  }
  auto finish = [&](Status s, const std::string& why = {}) {
    set_state(n, s, why);
    return s;
  };
  auto& cs = n.children;
  switch (n.kind) {
    case node_kind::sequence:
    case node_kind::sequence_star: {
      while (n.current < cs.size()) {
        const Status s = tick(*cs[n.current]);
        if (s == Status::running) return s;
        if (s == Status::failure) return finish(Status::failure);
        ++n.current;
      }
      return finish(Status::success);
    }
    case node_kind::selector:
    case node_kind::selector_star: {
      while (n.current < cs.size()) {
        const Status s = tick(*cs[n.current]);
        if (s == Status::running) return s;
        if (s == Status::success) return finish(Status::success);
        ++n.current;
      }
      return finish(Status::failure);
    }
    case node_kind::parallel_ff:
    case node_kind::parallel_fs: {
      bool all_done = true, any_success = false, any_failure = false;
      for (auto& c : cs) {
        const Status s = tick(*c);
        all_done &= s != Status::running;
        any_success |= s == Status::success;
        any_failure |= s == Status::failure;
      }
      if (n.kind == node_kind::parallel_ff && any_failure) {
        for (auto& c : cs) preempt(*c, "a parallel sibling failed");
        return finish(Status::failure);
      }
      if (n.kind == node_kind::parallel_fs && any_success) {
        for (auto& c : cs) preempt(*c, "a parallel sibling succeeded");
        return finish(Status::success);
      }
      if (!all_done) return Status::running;
      return finish(n.kind == node_kind::parallel_ff ? Status::success : Status::failure);
    }
    case node_kind::retry_on_fail: {
      if (cs.empty()) return finish(Status::success);
      const Status s = tick(*cs.front());
      if (s != Status::failure) return s == Status::success ? finish(Status::success) : s;
      if (n.attempts++ < n.retries && n.rebuild) {
        auto fresh = n.rebuild();
        cs.front() = std::move(fresh->children.front());
        observer_.on_message(env_.time(), n.path, "retrying (" + std::to_string(n.attempts) + " of " + std::to_string(n.retries) + ")");
        return Status::running;
      }
      return finish(Status::failure);
    }
    case node_kind::no_fail: {
      if (cs.empty()) return finish(Status::success);
      const Status s = tick(*cs.front());
      return s == Status::running ? s : finish(Status::success);
    }
    case node_kind::skill: break;
  }
  return Status::failure;
}

void Executor::preempt(Node& n, const std::string& why) {
  if (n.finished || !n.started) return;
  for (auto& c : n.children) preempt(*c, why);
  if (n.primitive) {
    n.primitive->on_preempt(*n.context);
    n.primitive->on_end(*n.context);
  }
  n.finished = true;
  set_state(n, Status::failure, "preempted: " + why);
}

}  // namespace ezs::runtime
