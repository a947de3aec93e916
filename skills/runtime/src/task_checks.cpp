// Task files: every skill known, every argument naming a parameter of its skill and fitting it (an element
// of the right class that exists, a literal of its datatype, a known term), the compound-skill tree rules
// applied to the task tree, a warning for inferred parameters the scene cannot ground, and the task's state
// followed from the scene (task_state_checks.cpp).

#include <functional>
#include <optional>
#include <set>

#include "ezskiros/ontology/limits.hpp"
#include "ezskiros/runtime/class_lattice.hpp"
#include "ezskiros/runtime/element_tree_reporter.hpp"
#include "ezskiros/runtime/grounding.hpp"
#include "ezskiros/runtime/launch_checker.hpp"
#include "ezskiros/runtime/literals.hpp"
#include "ezskiros/runtime/task_state_checks.hpp"
#include "ezskiros/runtime/term_relation_checks.hpp"

namespace ezs::runtime {

namespace {

class TaskChecker {
 public:
  TaskChecker(const LaunchInputs& in, const LaunchTrees& trees, Report& report, StartedSkills* started)
      : in_(in),
        task_(*in.task),
        trees_(trees),
        tree_(*trees.task),
        report_(report),
        lattice_(*in.loaded),
        file_(task_.file),
        started_(started) {}

  void run() {
    params();
    const tree_view view = tree_.records.view();
    description_view parent{param_records_.data(), param_records_.size(), {nullptr, nullptr, nullptr}, {0, 0, 0}};
    ElementTreeReporter rules_report(task_.name, parent, view, "task", param_values_, world());
    rules::tree(parent, view, rules_report);
    for (const auto& p : rules_report.problems()) report_.error(p.code, file_, static_cast<int>(p.line), p.message);
    std::vector<std::optional<Binding>> bindings(tree_.records.nodes.size());
    for (std::size_t i = 0; i < tree_.records.nodes.size(); ++i) {
      const node_record& n = tree_.records.nodes[i];
      if (n.kind == node_kind::skill && n.skill != nullptr) bindings[i] = arguments(n);
    }
    check_task_state(in_, trees_, bindings, report_, started_);
  }

 private:
  const LaunchInputs& in_;
  const Task& task_;
  const LaunchTrees& trees_;
  const TaskTree& tree_;
  Report& report_;
  ClassLattice lattice_;
  const std::string& file_;
  std::vector<param_record> param_records_;
  std::vector<std::string> param_values_;  // task parameter -> element IRI
  StartedSkills* started_;

  const WorldModel& world() const { return *in_.scene; }

  void params() {
    for (const auto& p : task_.params) {
      param_record r = blank_param();
      r.name = p.name;
      r.kind = param_kind::required;
      r.type = param_type::element;
      r.at = {file_.c_str(), static_cast<unsigned>(p.line)};
      const std::string type_iri = world().expand(p.type);
      r.cls = p.type.empty() ? nullptr : lattice_.find(type_iri);
      if (!p.type.empty() && r.cls == nullptr)
        report_.error("unknown-class", file_, p.line,
                      "task parameter '" + p.name + "' has class " + p.type + ", which the ontology does not declare");
      if (r.cls == nullptr) r.type = param_type::class_term;  // untyped: not compared by class
      const std::string iri = world().expand(p.value);
      const Element* e = iri.empty() ? nullptr : world().find(iri);
      if (e == nullptr)
        report_.error("missing-element", file_, p.line,
                      "task parameter '" + p.name + "' is " + p.value + ", which is not in the scene");
      else if (r.cls != nullptr && !world().is_a(*e, type_iri))
        report_.error(
            "element-class", file_, p.line,
            "task parameter '" + p.name + "' is " + p.value + ", a " + world().curie(e->type) + ", not a " + p.type);
      param_records_.push_back(r);
      param_values_.push_back(e != nullptr ? iri : std::string());
    }
  }

  /// A value that a tree built at start reads as a list of elements (StartValues::elements): each element is in
  /// the scene and of the class the read declares, as far as the scene at launch can tell (the skill checks
  /// them again against the world model when it starts).
  void listed_elements(const skill_info& s, int p, const TaskArg& a) {
    const StartCompound* start = trees_.start_of(&s);
    if (start == nullptr) return;
    std::set<const class_node*> classes;
    for (const StartTrace& t : start->traces)
      for (const auto& r : t.element_reads)
        if (r.param == p) classes.insert(r.cls);
    if (classes.empty()) return;
    const std::string what = "skill '" + std::string(s.name) + "' parameter '" + a.name + "' names ";
    for (const std::string& id : StartValues::split(a.value, ontology::limits::start_tree_nodes)) {
      const std::string iri = world().expand(id);
      const Element* e = iri.empty() ? nullptr : world().find(iri);
      if (e == nullptr) {
        report_.error("missing-element", file_, a.line,
                      what + id + ", which is not in the scene" + (iri.empty() ? " (unknown prefix)" : ""));
        continue;
      }
      for (const class_node* c : classes)
        if (!world().is_a(*e, std::string(c->iri)))
          report_.error("element-class", file_, a.line,
                        what + id + ", a " + world().curie(e->type) + "; its tree, built at start, needs a " +
                            std::string(c->curie));
    }
  }

  /// The values of a skill node's arguments, and the grounding of its inferred parameters. Returns the values
  /// where every argument is usable.
  std::optional<Binding> arguments(const node_record& n) {
    const skill_info& s = *n.skill;
    Binding binding(s.param_count);
    bool usable = true;
    for (int i = 0; i < n.binding_count; ++i) {
      const binding_record& b = tree_.records.bindings[static_cast<std::size_t>(n.first_binding + i)];
      const TaskArg a{std::string(b.child_param), std::string(b.element), static_cast<int>(b.at.line)};
      const int p = s.param_index(a.name);
      if (p < 0) {
        usable = false;
        continue;  // reported by the tree rules, with did-you-mean
      }
      const param_record& param = s.params[p];
      const std::string what = "skill '" + std::string(s.name) + "' parameter '" + a.name + "'";
      if (b.kind == binding_kind::remap) {  // a task parameter, checked once in params()
        binding[static_cast<std::size_t>(p)] = param_values_[static_cast<std::size_t>(b.parent_param)];
        continue;
      }
      if (!a.value.empty() && a.value[0] == '$') continue;  // names no task parameter: reported with the tree
      switch (param.type) {
        case param_type::element: {
          const std::string iri = world().expand(a.value);
          const Element* e = iri.empty() ? nullptr : world().find(iri);
          if (e == nullptr) {
            report_.error(
                "missing-element", file_, a.line,
                what + " is " + a.value + ", which is not in the scene" + (iri.empty() ? " (unknown prefix)" : ""));
            usable = false;
          } else if (!world().is_a(*e, std::string(param.cls->iri))) {
            report_.error("element-class", file_, a.line,
                          what + " is " + a.value + ", a " + world().curie(e->type) + "; it needs a " +
                              std::string(param.cls->curie));
            usable = false;
          } else {
            binding[static_cast<std::size_t>(p)] = iri;
          }
          break;
        }
        case param_type::literal:
          if (const std::string why = literal_problem(a.value, std::string(param.cls->iri)); !why.empty())
            report_.error("literal-datatype", file_, a.line,
                          what + " is \"" + a.value + "\", which " + why + " (" + std::string(param.cls->curie) + ")");
          binding[static_cast<std::size_t>(p)] = a.value;
          listed_elements(s, p, a);
          break;
        case param_type::class_term:
        case param_type::property_term: {
          const std::string iri = world().expand(a.value);
          const bool known = param.type == param_type::class_term ? in_.loaded->classes.count(iri) != 0
                                                                  : in_.loaded->properties.count(iri) != 0;
          if (!known)
            report_.error("unknown-term", file_, a.line,
                          what + " is " + a.value + ", which the ontology does not declare as a " +
                              (param.type == param_type::class_term ? "class" : "property"));
          binding[static_cast<std::size_t>(p)] = iri;
          break;
        }
      }
    }
    if (!usable) return std::nullopt;
    check_term_relations(s, binding, *in_.loaded, world(),
                         {"skill '" + std::string(s.name) + "': ", {}, file_, static_cast<int>(n.at.line)}, report_);
    bool grounded = false;  // by the skill manager: inferred parameters, and the robot
    for (std::size_t i = 0; i < s.param_count; ++i)
      grounded |= s.params[i].kind == param_kind::inferred || s.params[i].kind == param_kind::robot;
    if (!grounded) return binding;
    const GroundingResult g = ground(s, world(), binding, /*state_conditions=*/false);
    if (!g.ok)
      report_.warning("no-grounding", file_, static_cast<int>(n.at.line),
                      "skill '" + std::string(s.name) + "': " + g.message);
    return binding;
  }
};

}  // namespace

void check_task(const LaunchInputs& in, const LaunchTrees& trees, Report& report, StartedSkills* started) {
  if (in.task == nullptr || !trees.task || in.scene == nullptr || in.loaded == nullptr) return;
  TaskChecker(in, trees, report, started).run();
}

void check_implementations(const LaunchInputs& in, const LaunchTrees& trees, Report& report) {
  if (in.skills == nullptr || !trees.task) return;
  std::set<const skill_info*> seen;
  // The task's tree, then the tree of each compound skill it reaches: every primitive that could start.
  std::function<void(const any_tree&, const std::string& where)> visit = [&](const any_tree& t,
                                                                             const std::string& where) {
    for (const auto& n : t.nodes) {
      if (n.kind != node_kind::skill || n.skill == nullptr || !seen.insert(n.skill).second) continue;
      if (const std::vector<const any_tree*> subs = trees.trees_of(n.skill); !subs.empty()) {
        for (const any_tree* sub : subs)
          visit(*sub, "compound skill '" + std::string(n.skill->name) + "' has the child");
        continue;
      }
      const RegisteredSkill* s = in.skills->find(n.skill->name);
      if (s != nullptr && s->implemented) continue;
      report.error("missing-primitive", n.at.file, static_cast<int>(n.at.line),
                   where + " '" + std::string(n.skill->name) +
                       "', a primitive skill this program has no implementation of: it would fail when it starts");
    }
  };
  visit(trees.task->records, "the task has the skill");
}

}  // namespace ezs::runtime
