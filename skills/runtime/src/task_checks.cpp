// Task files: every skill known, every argument naming a parameter of its skill and fitting it (an element
// of the right class that exists, a literal of its datatype, a known term), the compound-skill tree rules
// applied to the task tree, and a warning for inferred parameters the scene cannot ground.

#include "ezskiros/runtime/class_lattice.hpp"
#include "ezskiros/runtime/grounding.hpp"
#include "ezskiros/runtime/launch_checker.hpp"
#include "ezskiros/runtime/literals.hpp"

namespace ezs::runtime {

namespace {

struct Converted {
  std::vector<node_record> nodes;
  std::vector<binding_record> bindings;
  std::vector<const TaskNode*> sources;  // the task node of each record
};

class TaskChecker {
 public:
  TaskChecker(const LaunchInputs& in, Report& report)
      : in_(in), task_(*in.task), report_(report), lattice_(*in.loaded), file_(task_.file) {}

  void run() {
    params();
    Converted c;
    convert(task_.root, c, -1);
    tree_view view{c.nodes.data(), c.nodes.size(), c.bindings.data(), c.bindings.size()};
    description_view parent{param_records_.data(), param_records_.size(), {nullptr, nullptr, nullptr}, {0, 0, 0}};
    tree_reporter rules_report(task_.name, parent, view, "task");
    rules::tree(parent, view, rules_report);
    for (const auto& p : rules_report.problems()) report_.error(p.code, file_, static_cast<int>(p.line), p.message);
    for (std::size_t i = 0; i < c.nodes.size(); ++i)
      if (c.nodes[i].kind == node_kind::skill && c.nodes[i].skill != nullptr) arguments(c, static_cast<int>(i));
  }

 private:
  const LaunchInputs& in_;
  const Task& task_;
  Report& report_;
  ClassLattice lattice_;
  const std::string& file_;
  std::vector<param_record> param_records_;
  std::vector<std::string> param_values_;  // task parameter -> element IRI

  const WorldModel& world() const { return *in_.scene; }

  void params() {
    for (const auto& p : task_.params) {
      param_record r{};
      r.name = p.name;
      r.kind = param_kind::required;
      r.type = param_type::element;
      r.at = {file_.c_str(), static_cast<unsigned>(p.line)};
      const std::string type_iri = world().expand(p.type);
      r.cls = p.type.empty() ? nullptr : lattice_.find(type_iri);
      if (!p.type.empty() && r.cls == nullptr)
        report_.error("unknown-class", file_, p.line, "task parameter '" + p.name + "' has class " + p.type + ", which the ontology does not declare");
      if (r.cls == nullptr) r.type = param_type::class_term;  // untyped: not compared by class
      const std::string iri = world().expand(p.value);
      const Element* e = iri.empty() ? nullptr : world().find(iri);
      if (e == nullptr)
        report_.error("missing-element", file_, p.line, "task parameter '" + p.name + "' is " + p.value + ", which is not in the scene");
      else if (r.cls != nullptr && !world().is_a(*e, type_iri))
        report_.error("element-class", file_, p.line,
                      "task parameter '" + p.name + "' is " + p.value + ", a " + world().curie(e->type) + ", not a " + p.type);
      param_records_.push_back(r);
      param_values_.push_back(e != nullptr ? iri : std::string());
    }
  }

  int convert(const TaskNode& n, Converted& c, int previous_sibling) {
    const int index = static_cast<int>(c.nodes.size());
    c.nodes.emplace_back();
    c.sources.push_back(&n);
    if (previous_sibling >= 0) c.nodes[static_cast<std::size_t>(previous_sibling)].next_sibling = index;
    node_record r{};
    r.kind = n.kind;
    r.retries = n.retries;
    r.at = {file_.c_str(), static_cast<unsigned>(n.line)};
    if (n.kind == node_kind::skill) {
      if (n.skill == task_.name) {
        report_.error("task-cycle", file_, n.line, "task '" + task_.name + "' references itself");
      } else if (const RegisteredSkill* s = in_.skills->find(n.skill)) {
        r.skill = s->info;
      } else {
        const std::string guess = closest_name(n.skill, in_.skills->names());
        report_.error("unknown-skill", file_, n.line,
                      "unknown skill '" + n.skill + "'" + (guess.empty() ? std::string() : " (did you mean '" + guess + "'?)"));
      }
      if (r.skill == nullptr) {
        r.kind = node_kind::no_fail;  // reported above; an empty placeholder for the tree rules
        c.nodes[static_cast<std::size_t>(index)] = r;
        return index;
      }
      r.first_binding = static_cast<int>(c.bindings.size());
      for (const auto& a : n.args) c.bindings.push_back(binding(a, r.skill));
      r.binding_count = static_cast<int>(n.args.size());
      c.nodes[static_cast<std::size_t>(index)] = r;
      return index;
    }
    c.nodes[static_cast<std::size_t>(index)] = r;
    if (n.children.empty())
      report_.error("empty-processor", file_, n.line,
                    std::string("<") + processor_name(n.kind) +
                        "> has no children: it would end at once, without doing anything");
    int prev = -1;
    for (const auto& child : n.children) {
      const int ci = convert(child, c, prev);
      if (prev < 0) c.nodes[static_cast<std::size_t>(index)].first_child = ci;
      prev = ci;
    }
    return index;
  }

  binding_record binding(const TaskArg& a, const skill_info* skill) {
    binding_record b{};
    b.child_param = a.name;
    b.at = {file_.c_str(), static_cast<unsigned>(a.line)};
    if (!a.value.empty() && a.value[0] == '$') {
      b.kind = binding_kind::remap;
      const std::string var = a.value.substr(1);
      for (std::size_t i = 0; i < task_.params.size(); ++i)
        if (task_.params[i].name == var) b.parent_param = static_cast<int>(i);
      if (b.parent_param < 0) {
        report_.error("unknown-task-parameter", file_, a.line, "'" + a.value + "' names no task parameter");
        b.kind = binding_kind::specify_element;  // constant: keeps the rules from reading a missing parameter
      }
      return b;
    }
    const int p = skill != nullptr ? skill->param_index(a.name) : -1;
    const param_type type = p >= 0 ? skill->params[p].type : param_type::element;
    b.kind = type == param_type::literal ? binding_kind::specify_literal
             : type == param_type::element ? binding_kind::specify_element
                                           : binding_kind::specify_term;
    b.element = a.value;
    return b;
  }

  /// The values of a skill node's arguments, and the grounding of its inferred parameters.
  void arguments(const Converted& c, int node) {
    const node_record& n = c.nodes[static_cast<std::size_t>(node)];
    const skill_info& s = *n.skill;
    const TaskNode& src = *c.sources[static_cast<std::size_t>(node)];
    Binding binding(s.param_count);
    bool usable = true;
    for (const auto& a : src.args) {
      const int p = s.param_index(a.name);
      if (p < 0) {
        usable = false;
        continue;  // reported by the tree rules, with did-you-mean
      }
      const param_record& param = s.params[p];
      const std::string what = "skill '" + std::string(s.name) + "' parameter '" + a.name + "'";
      if (!a.value.empty() && a.value[0] == '$') {
        for (std::size_t i = 0; i < task_.params.size(); ++i)
          if ("$" + task_.params[i].name == a.value) binding[static_cast<std::size_t>(p)] = param_values_[i];
        continue;
      }
      switch (param.type) {
        case param_type::element: {
          const std::string iri = world().expand(a.value);
          const Element* e = iri.empty() ? nullptr : world().find(iri);
          if (e == nullptr) {
            report_.error("missing-element", file_, a.line, what + " is " + a.value + ", which is not in the scene" +
                                                              (iri.empty() ? " (unknown prefix)" : ""));
            usable = false;
          } else if (!world().is_a(*e, std::string(param.cls->iri))) {
            report_.error("element-class", file_, a.line,
                          what + " is " + a.value + ", a " + world().curie(e->type) + "; it needs a " + std::string(param.cls->curie));
            usable = false;
          } else {
            binding[static_cast<std::size_t>(p)] = iri;
          }
          break;
        }
        case param_type::literal:
          if (const std::string why = literal_problem(a.value, std::string(param.cls->iri)); !why.empty())
            report_.error("literal-datatype", file_, a.line, what + " is \"" + a.value + "\", which " + why + " (" + std::string(param.cls->curie) + ")");
          binding[static_cast<std::size_t>(p)] = a.value;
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
    if (!usable) return;
    bool has_inferred = false;
    for (std::size_t i = 0; i < s.param_count; ++i) has_inferred |= s.params[i].kind == param_kind::inferred;
    if (!has_inferred) return;
    const GroundingResult g = ground(s, world(), binding, /*state_conditions=*/false);
    if (!g.ok) report_.warning("no-grounding", file_, src.line, "skill '" + std::string(s.name) + "': " + g.message);
  }

};

}  // namespace

void check_task(const LaunchInputs& in, Report& report) {
  if (in.task == nullptr || in.scene == nullptr || in.loaded == nullptr || in.skills == nullptr) return;
  TaskChecker(in, report).run();
}

void check_configured_trees(const LaunchInputs& in, Report& report) {
  if (in.skills == nullptr) return;
  for (const auto& name : in.skills->names()) {
    const RegisteredSkill& s = *in.skills->find(name);
    if (!s.configured) continue;
    const any_tree t = s.tree(in.config);
    for (const auto& p : check_tree(*s.info, t.view())) report.error(p.code, p.file, static_cast<int>(p.line), p.message);
  }
}

}  // namespace ezs::runtime
