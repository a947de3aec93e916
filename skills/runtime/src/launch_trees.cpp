// Builds the task's tree and every compound skill's tree once (launch_trees.hpp). A task file's node becomes
// the same node_record/binding_record form `expand()` produces, so the tree rules, the launch checks and the
// executor all read one form.
#include "ezskiros/runtime/launch_trees.hpp"

#include <algorithm>
#include <exception>
#include <functional>
#include <set>
#include <utility>

#include "ezskiros/ontology/limits.hpp"
#include "ezskiros/runtime/launch_checker.hpp"
#include "ezskiros/runtime/literals.hpp"

namespace ezs::runtime {

namespace {

class TaskConverter {
 public:
  TaskConverter(const Task& task, const SkillRegistry& skills, Report& report, TaskTree& out)
      : task_(task), skills_(skills), report_(report), out_(out) {}

  /// False where a node could not be converted (an unknown skill): the tree cannot run.
  bool run() {
    for (const auto& p : task_.params) out_.params.push_back(&p);
    convert(task_.root, -1);
    return ok_;
  }

 private:
  const Task& task_;
  const SkillRegistry& skills_;
  Report& report_;
  TaskTree& out_;
  bool ok_ = true;

  any_tree& tree() { return out_.records; }
  source_line at(int line) { return {tree().keep_file(task_.file.c_str()), static_cast<unsigned>(line)}; }

  int convert(const TaskNode& n, int previous_sibling) {
    const int index = static_cast<int>(tree().nodes.size());
    tree().nodes.emplace_back();
    if (previous_sibling >= 0) tree().nodes[static_cast<std::size_t>(previous_sibling)].next_sibling = index;
    node_record r{};
    r.kind = n.kind;
    r.retries = n.retries;
    r.at = at(n.line);
    if (n.kind == node_kind::skill) {
      if (n.skill == task_.name) {
        report_.error("task-cycle", task_.file, n.line, "task '" + task_.name + "' references itself");
      } else if (const RegisteredSkill* s = skills_.find(n.skill)) {
        r.skill = s->info;
      } else {
        const std::string guess = closest_name(n.skill, skills_.names());
        report_.error(
            "unknown-skill", task_.file, n.line,
            "unknown skill '" + n.skill + "'" + (guess.empty() ? std::string() : " (did you mean '" + guess + "'?)"));
      }
      if (r.skill == nullptr) {
        ok_ = false;
        r.kind = node_kind::no_fail;  // reported above; an empty placeholder for the tree rules
        tree().nodes[static_cast<std::size_t>(index)] = r;
        return index;
      }
      r.first_binding = static_cast<int>(tree().bindings.size());
      for (const auto& a : n.args) tree().bindings.push_back(binding(a, *r.skill));
      r.binding_count = static_cast<int>(n.args.size());
      tree().nodes[static_cast<std::size_t>(index)] = r;
      return index;
    }
    tree().nodes[static_cast<std::size_t>(index)] = r;
    if (n.children.empty())
      report_.error("empty-processor", task_.file, n.line,
                    std::string("<") + processor_name(n.kind) +
                        "> has no children: it would end at once, without doing anything");
    int prev = -1;
    for (const auto& child : n.children) {
      const int ci = convert(child, prev);
      if (prev < 0) tree().nodes[static_cast<std::size_t>(index)].first_child = ci;
      prev = ci;
    }
    return index;
  }

  /// `$P` is the task parameter P; anything else is a value of the skill parameter's type, as written.
  binding_record binding(const TaskArg& a, const skill_info& skill) {
    binding_record b{};
    b.child_param = tree().keep(a.name);
    b.child_index = skill.param_index(a.name);
    b.at = at(a.line);
    if (!a.value.empty() && a.value[0] == '$') {
      b.kind = binding_kind::remap;
      const std::string_view var = std::string_view(a.value).substr(1);
      for (std::size_t i = 0; i < task_.params.size(); ++i)
        if (task_.params[i].name == var) b.parent_param = static_cast<int>(i);
      if (b.parent_param < 0) {
        report_.error("unknown-task-parameter", task_.file, a.line, "'" + a.value + "' names no task parameter");
        b.kind = binding_kind::specify_element;  // constant: keeps the rules from reading a missing parameter
        ok_ = false;
      }
      b.element = tree().keep(a.value);
      return b;
    }
    const int p = b.child_index;
    const param_type type = p >= 0 ? skill.params[p].type : param_type::element;
    b.kind = type == param_type::literal   ? binding_kind::specify_literal
             : type == param_type::element ? binding_kind::specify_element
                                           : binding_kind::specify_term;
    if (p >= 0 && type != param_type::element && type != param_type::literal) b.term_type = type;
    b.element = tree().keep(a.value);
    return b;
  }
};

/// Compound skills whose trees reach themselves would never finish expanding at run time.
class CycleFinder {
 public:
  CycleFinder(const LaunchTrees& trees, Report& report) : trees_(trees), report_(report) {}
  bool run() {
    for (const auto& [skill, tree] : trees_.compounds) visit(skill);
    for (const auto& [skill, start] : trees_.built_at_start) visit(skill);
    return ok_;
  }

 private:
  const LaunchTrees& trees_;
  Report& report_;
  std::map<const skill_info*, int> state_;  // 1: on the current path, 2: done
  std::vector<const skill_info*> path_;
  std::set<std::pair<std::string, unsigned>> reported_;
  bool ok_ = true;

  void visit(const skill_info* s) {
    const std::vector<const any_tree*> trees = trees_.trees_of(s);
    if (trees.empty() || state_[s] == 2) return;
    state_[s] = 1;
    path_.push_back(s);
    for (const any_tree* t : trees) visit_children(s, *t);
    path_.pop_back();
    state_[s] = 2;
  }

  void visit_children(const skill_info* s, const any_tree& t) {
    for (const auto& n : t.nodes) {
      if (n.kind != node_kind::skill || n.skill == nullptr) continue;
      if (state_[n.skill] != 1) {
        visit(n.skill);
        continue;
      }
      // Traces of one tree built at start share their children's lines: one report per line.
      if (!reported_.emplace(n.at.file != nullptr ? n.at.file : "", n.at.line).second) continue;
      std::string chain;
      bool on = false;
      for (const skill_info* p : path_) {
        on = on || p == n.skill;
        if (on) chain += "'" + std::string(p->name) + "' -> ";
      }
      report_.error("compound-cycle", n.at.file, static_cast<int>(n.at.line),
                    "compound skill '" + std::string(s->name) + "' has '" + std::string(n.skill->name) +
                        "' as a descendant of itself (" + chain + "'" + std::string(n.skill->name) +
                        "'): its tree would never end");
      ok_ = false;
    }
  }
};

/// A tree built at launch can carry what the compile-time check refuses in `expand() const`: a retry count out
/// of range, a latch with no skill before it in a sequence (the same rule, rules::check_structure).
class structure_reporter {
 public:
  structure_reporter(const skill_info& owner, const any_tree& t, Report& report)
      : skill_("compound skill '" + std::string(owner.name) + "': "), tree_(t), report_(report) {}
  void retry_count(int node) {
    const node_record& n = tree_.nodes[static_cast<std::size_t>(node)];
    report_.error("retry-count", n.at.file, static_cast<int>(n.at.line),
                  skill_ + "retry_on_fail(" + std::to_string(n.retries) + ", ...) needs 0.." +
                      std::to_string(max_retries) + " retries");
    ok_ = false;
  }
  void latch(int node) {
    const node_record& child = tree_.nodes[static_cast<std::size_t>(node)];
    report_.error("latch", child.at.file, static_cast<int>(child.at.line),
                  skill_ + "ezs::latch(" +
                      (child.kind == node_kind::skill ? std::string(child.skill->name)
                                                      : "a " + std::string(processor_name(child.kind))) +
                      ") needs a skill just before it in a sequence");
    ok_ = false;
  }
  [[nodiscard]] bool ok() const { return ok_; }

 private:
  std::string skill_;
  const any_tree& tree_;
  Report& report_;
  bool ok_ = true;
};

bool built_as_the_compiler_requires(const skill_info& owner, const any_tree& t, Report& report) {
  structure_reporter found(owner, t, report);
  rules::check_structure(t.view(), found);
  return found.ok();
}

/// Traces a tree built at start once per combination of the flags it reads (StartValues::flag), with
/// stand-in values; a flag found in one branch is traced only there.
StartCompound trace_at_launch(const RegisteredSkill& s, std::size_t bound) {
  StartCompound out;
  out.build = s.start_tree;
  const std::vector<std::string> values = stand_in_values(*s.info);
  std::function<void(const std::map<std::string, bool>&)> explore = [&](const std::map<std::string, bool>& fixed) {
    if (out.traces.size() >= bound) {
      out.cut = true;
      return;
    }
    const StartValues v(*s.info, values, /*traced=*/true, fixed, ontology::limits::start_tree_nodes);
    StartTrace t{fixed, {}, {}, {}};
    try {
      t.tree = s.start_tree(v);
    } catch (const std::exception& e) {
      t.failure = e.what();
    } catch (...) {
      t.failure = "something that is not a std::exception";
    }
    t.element_reads = v.element_reads();
    const auto open = std::find_if(v.flags_read().begin(), v.flags_read().end(),
                                   [&](const std::string& f) { return fixed.count(f) == 0; });
    if (open == v.flags_read().end() || !t.failure.empty()) {
      out.traces.push_back(std::move(t));
      return;
    }
    const std::string flag = *open;
    for (const bool value : {true, false}) {
      std::map<std::string, bool> next = fixed;
      next.emplace(flag, value);
      explore(next);
    }
  };
  explore({});
  return out;
}

}  // namespace

std::string StartTrace::traced_with() const {
  std::string out;
  for (const auto& [k, v] : flags) out += (out.empty() ? "" : ", ") + k + "=" + (v ? "true" : "false");
  return out.empty() ? out : " (traced at launch with " + out + ")";
}

std::set<const skill_info*> LaunchTrees::reached_from_task() const {
  std::set<const skill_info*> out;
  std::vector<const any_tree*> todo;
  if (task) todo.push_back(&task->records);
  while (!todo.empty()) {
    const any_tree* t = todo.back();
    todo.pop_back();
    for (const node_record& n : t->nodes)
      if (n.kind == node_kind::skill && n.skill != nullptr && out.insert(n.skill).second)
        for (const any_tree* sub : trees_of(n.skill)) todo.push_back(sub);
  }
  return out;
}

std::vector<std::string> stand_in_values(const skill_info& skill) {
  std::vector<std::string> out(skill.param_count);
  for (std::size_t p = 0; p < skill.param_count; ++p) {
    const param_record& r = skill.params[p];
    if (r.has_default)
      out[p] = r.default_term != nullptr ? std::string(r.default_term->iri) : literal_text(r.default_literal);
  }
  return out;
}

Report check_start_elements(const skill_info& owner, const any_tree& tree, const WorldModel& world) {
  Report out;
  for (const node_record& n : tree.nodes) {
    if (n.kind != node_kind::skill || n.skill == nullptr) continue;
    for (int i = 0; i < n.binding_count; ++i) {
      const binding_record& b = tree.bindings[static_cast<std::size_t>(n.first_binding + i)];
      const int p = b.child_index;
      if (b.kind != binding_kind::specify_element || p < 0) continue;
      const param_record& param = n.skill->params[p];
      const std::string value(b.element), iri = world.expand(value);
      const Element* e = iri.empty() ? nullptr : world.find(iri);
      const std::string what = "compound skill '" + std::string(owner.name) + "': child '" +
                               std::string(n.skill->name) + "' parameter '" + std::string(param.name) + "' is " + value;
      const std::string file = b.at.file != nullptr ? b.at.file : "";
      if (e == nullptr)
        out.error("missing-element", file, static_cast<int>(b.at.line),
                  what + ", which is not in the world model [docs/troubleshooting.md#missing-element]");
      else if (param.cls != nullptr && !world.is_a(*e, std::string(param.cls->iri)))
        out.error("element-class", file, static_cast<int>(b.at.line),
                  what + ", a " + world.curie(e->type) + "; it needs a " + std::string(param.cls->curie) +
                      " [docs/troubleshooting.md#element-class]");
    }
  }
  return out;
}

Report check_built_tree(const skill_info& owner, const any_tree& tree) {
  Report out;
  built_as_the_compiler_requires(owner, tree, out);
  for (const auto& p : check_tree(owner, tree.view())) out.error(p.code, p.file, static_cast<int>(p.line), p.message);
  return out;
}

LaunchTrees build_launch_trees(const Task* task, const SkillRegistry& skills, const LaunchConfig& config,
                               Report& report) {
  LaunchTrees out;
  bool structure_ok = true;
  for (const auto& name : skills.names()) {
    const RegisteredSkill& s = *skills.find(name);
    if (!s.compound) continue;
    if (s.built_at_start) {  // its traces are checked by check_start_trees, the real tree when it starts
      out.built_at_start[s.info] = trace_at_launch(s, ontology::limits::configuration_traces);
      continue;
    }
    // A fresh log of reads: the configuration checks trace the skill themselves (config_traces.hpp).
    const LaunchConfig c = config.traced();
    try {
      const any_tree& t = out.compounds.emplace(s.info, s.tree(c)).first->second;
      structure_ok = built_as_the_compiler_requires(*s.info, t, report) && structure_ok;
    } catch (const std::exception& e) {  // a configured value expand() could not use (std::stoi, ...)
      const source_line at = c.uses().empty() ? no_source_line : c.uses().back().at;
      report.error("configured-tree", at.file, static_cast<int>(at.line),
                   "compound skill '" + std::string(s.info->name) + "': expand() threw \"" + e.what() +
                       "\" after reading the configuration here");
      structure_ok = false;
    }
  }
  out.runnable = CycleFinder(out, report).run() && structure_ok;
  if (task != nullptr) {
    out.task.emplace();
    out.task->name = task->name;
    out.task->file = task->file;
    out.runnable = TaskConverter(*task, skills, report, *out.task).run() && out.runnable;
  }
  return out;
}

}  // namespace ezs::runtime
