#include "ezskiros/runtime/executor.hpp"

#include <exception>

#include "ezskiros/ontology/limits.hpp"
#include "ezskiros/runtime/literals.hpp"
#include "ezskiros/runtime/processors.hpp"
#include "ezskiros/runtime/skill_node.hpp"
#include "ezskiros/runtime/unset_node.hpp"

namespace ezs::runtime {

namespace {
const std::string kEmpty;
const std::string kContain = "http://rvmi.aau.dk/ontologies/skiros.owl#contain";
constexpr int kMaxCompoundDepth = 64;  // a cycle is a launch error (compound-cycle); this only bounds the stack
}  // namespace

const std::string& PrimitiveContext::value_at(int i) const {
  return i >= 0 && static_cast<std::size_t>(i) < params.size() ? params[static_cast<std::size_t>(i)] : kEmpty;
}
const std::string& PrimitiveContext::param(std::string_view name) const {
  return value_at(skill.param_index(name));
}
void PrimitiveContext::relate(const std::string& s, const std::string& p, const std::string& o) const {
  if (world.relate(s, p, o))
    observer.on_world_change(environment.time(), "+ " + world.curie(s) + " " + world.curie(p) + " " + world.curie(o));
}
void PrimitiveContext::unrelate(const std::string& s, const std::string& p, const std::string& o) const {
  if (world.unrelate(s, p, o))
    observer.on_world_change(environment.time(), "- " + world.curie(s) + " " + world.curie(p) + " " + world.curie(o));
}
std::string PrimitiveContext::create(int index, const std::string& class_iri, const std::string& container) const {
  Element e;
  e.type = class_iri;
  const std::string id = world.add(std::move(e)).id;
  observer.on_world_change(environment.time(), "+ " + world.curie(id) + " a " + world.curie(class_iri));
  relate(container, kContain, id);
  if (index >= 0 && static_cast<std::size_t>(index) < params.size()) params[static_cast<std::size_t>(index)] = id;
  return id;
}
void set_value_reported(WorldModel& world, ExecutionObserver& observer, double time, const std::string& id,
                        const std::string& property, const Literal& value) {
  if (world.set_value(id, property, value))
    observer.on_world_change(time, "= " + world.curie(id) + " " + world.curie(property) + " \"" + value.lexical + "\"");
}
void PrimitiveContext::set_value(const std::string& id, const std::string& p, const Literal& v) const {
  set_value_reported(world, observer, environment.time(), id, p, v);
}

/// Builds the running tree from the launch's records, before the first tick.
class Executor::Builder {
 public:
  Builder(Executor& e, const LaunchTrees& trees, RunContext& run) : e_(e), trees_(trees), run_(run) {}

  std::vector<TreeEntry> entries;
  std::string problem;  // why the tree cannot run, if it cannot

  std::unique_ptr<BehaviourNode> build(const any_tree& t, int index, Scope scope, const std::string& parent_path,
                                       bool task_level, int depth) {
    const node_record& r = t.nodes[static_cast<std::size_t>(index)];
    const std::string name = r.kind == node_kind::skill ? std::string(r.skill->name) : processor_name(r.kind);
    const std::string path =
        parent_path + "/" + name + (task_level ? "@" + std::to_string(r.at.line) : "#" + std::to_string(index));
    entries.push_back({path, parent_path, processor_name(r.kind), r.kind == node_kind::skill ? name : ""});
    if (r.kind == node_kind::unset)
      return std::make_unique<UnsetNode>(
          run_, path, std::string(t.bindings[static_cast<std::size_t>(r.first_binding)].child_param), scope.shared);
    if (r.kind != node_kind::skill) {
      auto node = make_processor(r.kind, r.retries, run_, path);
      const SkillNode* previous = nullptr;  // the sibling a latched child reads (ezs::latch)
      for (int c = r.first_child; c >= 0; c = t.nodes[static_cast<std::size_t>(c)].next_sibling) {
        std::unique_ptr<BehaviourNode> child = build(t, c, scope, path, task_level, depth);
        auto* skill = dynamic_cast<SkillNode*>(child.get());
        if (skill != nullptr && t.nodes[static_cast<std::size_t>(c)].latched) skill->latch_to(previous);
        previous = skill;
        node->add_child(std::move(child));
      }
      return node;
    }
    const any_tree* compound = trees_.tree_of(r.skill);
    const StartCompound* at_start = trees_.start_of(r.skill);
    PrimitiveFactory implementation;
    if (compound == nullptr && at_start == nullptr) {
      auto it = e_.primitives_.find(name);
      if (it != e_.primitives_.end())
        implementation = it->second;
      else if (problem.empty())
        problem = path + ": no implementation of primitive '" + name + "'";
    }
    auto node = std::make_unique<SkillNode>(run_, path, *r.skill, e_.world_, e_.env_, scope,
                                            t.bindings.data() + r.first_binding, r.binding_count, implementation);
    if (at_start != nullptr) {
      node->build_on_start([this, &skill = *r.skill, at_start, path, depth](const Binding& values, Scope inner) {
        return build_at_start(skill, *at_start, values, inner, path, depth);
      });
      return node;
    }
    if (compound != nullptr) {
      if (depth >= kMaxCompoundDepth) {
        if (problem.empty()) problem = path + ": compound skills nested more than 64 deep";
        return node;
      }
      node->add_child(build(*compound, 0, node->scope(), path, false, depth + 1));
    }
    return node;
  }

  /// A compound's tree built when it starts: built from its values, checked with the rules the launch checks
  /// ran on its traces, then made into running nodes, which the observer receives.
  BuiltAtStart build_at_start(const skill_info& skill, const StartCompound& at_start, const Binding& values,
                              Scope scope, const std::string& path, int depth) {
    BuiltAtStart out;
    if (depth >= kMaxCompoundDepth) {
      out.problem = "compound skills nested more than 64 deep";
      return out;
    }
    try {
      out.records = std::make_unique<any_tree>(
          at_start.build(StartValues(skill, values, false, {}, ontology::limits::start_tree_nodes)));
    } catch (const std::exception& e) {
      out.problem =
          std::string("expand(const StartValues&) threw: ") + e.what() + " [docs/troubleshooting.md#start-tree]";
      return out;
    } catch (...) {  // mid-task: nothing may escape the tick, which would leave the robot as it is
      out.problem =
          "expand(const StartValues&) threw something that is not a std::exception "
          "[docs/troubleshooting.md#start-tree]";
      return out;
    }
    if (out.records->nodes.size() > ontology::limits::start_tree_nodes) {
      out.problem = "its tree, built at start, has " + std::to_string(out.records->nodes.size()) +
                    " nodes, more than " + std::to_string(ontology::limits::start_tree_nodes) +
                    " (docs/hardening.md, \"Limits\") [docs/troubleshooting.md#start-tree]";
      out.records.reset();
      return out;
    }
    if (out.records->nodes.empty()) {
      out.problem = "expand(const StartValues&) built no tree [docs/troubleshooting.md#start-tree]";
      return out;
    }
    Report found = check_built_tree(skill, *out.records);
    if (found.problems.empty()) found = check_start_elements(skill, *out.records, e_.world_);
    if (!found.problems.empty()) {
      const Problem& p = found.problems.front();
      const std::string where = p.file.empty() ? std::string() : " at " + p.file + ":" + std::to_string(p.line);
      out.problem = "its tree, built at start, has a problem" + where + ": " + p.message;
      return out;
    }
    const std::size_t first = entries.size();
    const std::string outer_problem = std::move(problem);
    problem.clear();
    out.root = build(*out.records, 0, scope, path, false, depth + 1);
    if (!problem.empty()) {
      out.problem = std::move(problem);
      out.root.reset();
    } else {
      run_.observer.on_subtree(
          std::vector<TreeEntry>(entries.begin() + static_cast<std::ptrdiff_t>(first), entries.end()));
    }
    entries.resize(first);
    problem = outer_problem;
    return out;
  }

 private:
  Executor& e_;
  const LaunchTrees& trees_;
  RunContext& run_;
};

Executor::Executor(std::map<std::string, PrimitiveFactory> primitives, WorldModel& world, Environment& environment,
                   ExecutionObserver& observer)
    : primitives_(std::move(primitives)), world_(world), env_(environment), observer_(observer) {}

Executor::~Executor() = default;

ExecutionResult Executor::run(const LaunchTrees& trees, double max_seconds) {
  ExecutionResult r;
  r.time = env_.time();
  if (!trees.task || trees.task->records.nodes.empty() || !trees.runnable) {
    r.failure = !trees.task ? "no task to run" : "the task's tree has problems found at launch";
    return r;
  }
  const TaskTree& task = *trees.task;
  // The task's parameters are the scope of its top-level nodes, as a compound's are of its tree.
  std::vector<param_record> params;
  Binding values;
  for (const TaskParam* p : task.params) {
    param_record pr = blank_param();
    pr.name = p->name;
    params.push_back(pr);
    values.push_back(world_.expand(p->value));
  }
  RunContext run{observer_, env_, {}};
  Builder builder(*this, trees, run);
  const Scope scope{params.data(), params.size(), &values, nullptr};
  std::unique_ptr<BehaviourNode> root = builder.build(task.records, 0, scope, task.name, true, 0);
  if (!builder.problem.empty()) {
    r.failure = builder.problem;
    return r;
  }
  observer_.on_tree(builder.entries);

  const double end = env_.time() + max_seconds;
  observer_.on_message(env_.time(), task.name, "task '" + task.name + "' starts");
  Status s = Status::running;
  while (s == Status::running) {
    if (stop_requested_.load(std::memory_order_relaxed)) {
      root->preempt("stopped from outside");
      s = Status::failure;
      r.preempted = true;
      r.failure = "the task was stopped from outside";
      observer_.on_message(env_.time(), task.name, "task '" + task.name + "' preempted");
      break;
    }
    env_.perceive(world_, observer_);
    s = root->tick();
    if (s != Status::running) break;
    env_.advance();
    if (env_.time() > end) {
      root->preempt("out of time");
      s = Status::failure;
      r.failure = "the task did not finish within " + number_text(max_seconds) + " s";
    }
  }
  r.status = s;
  r.time = env_.time();
  if (r.failure.empty()) r.failure = run.first_failure;
  return r;
}

}  // namespace ezs::runtime
