// Configured compound skills at launch (docs/launch-checks.md#configured-values): every alternative of their
// choices traced and checked with the tree rules, every read of the configuration solved against the values
// given and the scene, every configured value held against the child parameter it is bound to, and keys no
// skill reads reported.

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

#include "ezskiros/ontology/limits.hpp"
#include "ezskiros/runtime/config_traces.hpp"
#include "ezskiros/runtime/element_tree_reporter.hpp"
#include "ezskiros/runtime/launch_checker.hpp"
#include "ezskiros/runtime/literals.hpp"
#include "ezskiros/runtime/term_relation_checks.hpp"

namespace ezs::runtime {

namespace {

/// Where a configured value came from, for messages and for where to report: the configuration file's
/// line, or the skill's source where the value came from --config or a fallback.
struct Given {
  std::string text;  // "given at task.yaml:3", "given with --config", "its default", "not given"
  std::string file;
  int line = 0;
};

Given given_for(const LaunchConfig& config, const std::string& key, source_line use) {
  if (const LaunchConfig::entry* e = config.find(key)) {
    if (!e->from.file.empty())
      return {"given at " + e->from.file + ":" + std::to_string(e->from.line), e->from.file, e->from.line};
    return {"given with --config", use.file, static_cast<int>(use.line)};
  }
  return {"its default", use.file, static_cast<int>(use.line)};
}

/// "stow.hpp:25": where a skill's source reads or binds a value, short (the report names the file in full).
std::string place(source_line at) {
  const std::string_view f(at.file);
  return std::string(f.substr(f.find_last_of('/') + 1)) + ":" + std::to_string(at.line);
}

std::string what_read(const config_use& u) {
  switch (u.read) {
    case config_read::element:
      return "an element of class " + std::string(u.type->curie);
    case config_read::literal:
      return "a " + std::string(u.type->curie);
    case config_read::term:
      return u.type->iri == class_term::iri ? "a class" : "a property";
    case config_read::choice: {
      std::string alts;
      for (const auto& a : u.alternatives) alts += (alts.empty() ? "" : ", ") + a;
      return "one of " + alts;
    }
    case config_read::text:
      break;
  }
  return "a string";
}

class ConfigChecker {
 public:
  ConfigChecker(const LaunchInputs& in, const LaunchTrees& trees, Report& report)
      : in_(in), trees_(trees), report_(report) {}

  void run() {
    reached_ = trees_.reached_from_task();
    for (const auto& name : in_.skills->names()) {
      const RegisteredSkill& s = *in_.skills->find(name);
      if (s.configured) skill(s);
    }
    unread_keys();
  }

 private:
  const LaunchInputs& in_;
  const LaunchTrees& trees_;
  Report& report_;
  std::set<std::string> read_keys_;
  std::set<const skill_info*> reached_;            // the skills the task can run: only they need their keys given
  const std::vector<config_use>* uses_ = nullptr;  // the current skill's reads
  std::set<std::tuple<std::string, std::string, int, std::string>> reported_;

  bool can_check_values() const { return in_.scene != nullptr && in_.loaded != nullptr; }

  /// The tree rules on a traced tree; with a scene, its configured element ids are compared as IRIs (the
  /// sibling rule takes `skiros:Product-9` and its IRI for one element).
  std::vector<description_problem> tree_problems(const skill_info& s, const tree_view& t) const {
    return in_.scene != nullptr ? check_tree_in(s, t, *in_.scene) : check_tree(s, t);
  }

  /// Reports `p` with `with` (which trace found it) unless this skill's checks reported the same problem
  /// (code, file, line, message) already: an alternative's problem only where the running tree has none.
  void add(Problem p, const std::string& with = {}) {
    if (!reported_.emplace(p.code, p.file, p.line, p.message).second) return;
    const std::size_t ref = p.message.rfind(" [docs/");
    p.message.insert(ref == std::string::npos ? p.message.size() : ref, with);
    report_.problems.push_back(std::move(p));
  }

  void skill(const RegisteredSkill& s) {
    const std::string who = "compound skill '" + std::string(s.info->name) + "'";
    const ConfigTraces traced = trace_configurations(s, in_.config, ontology::limits::configuration_traces);
    reported_.clear();
    uses_ = &traced.uses;
    // The running tree first: its problems are reported as they are; an alternative's only where they differ.
    if (const any_tree* running = trees_.tree_of(s.info)) {
      for (const auto& p : tree_problems(*s.info, running->view()))
        add({Severity::error, p.code, p.file, static_cast<int>(p.line), p.message});
      if (can_check_values()) bound_values(s, *running, "");
    }
    std::set<std::string> choices;
    for (const auto& u : traced.uses)
      if (u.read == config_read::choice) choices.insert(u.key);
    for (const ConfigTrace& t : traced.traces) {
      const std::string with = " (traced with " + describe_choices(t.choices) + ")";
      if (selected(t)) continue;  // the running tree, checked above (launch_trees.cpp reports if it threw)
      if (!t.failure.empty()) {
        add({Severity::error, "configured-tree", t.last_read.file, static_cast<int>(t.last_read.line),
             who + ": expand() threw \"" + t.failure + "\" after reading the configuration here"},
            t.choices.empty() ? "" : with);
        continue;
      }
      for (const auto& p : tree_problems(*s.info, t.tree.view()))
        add({Severity::error, p.code, p.file, static_cast<int>(p.line), p.message}, with);
      if (can_check_values()) bound_values(s, t.tree, with);
    }
    const source_line first_choice = first_choice_read(traced);
    if (traced.cut)
      report_.warning("trace-bound", first_choice.file, static_cast<int>(first_choice.line),
                      who + ": its choices have more than " + std::to_string(ontology::limits::configuration_traces) +
                          " combinations; the first " + std::to_string(traced.traces.size()) +
                          " were traced and checked (docs/hardening.md, \"Limits\")");
    if (!choices.empty() && (!trees_.task || reached_.count(s.info) != 0)) {  // what this launch can run
      std::string keys;
      for (const auto& k : choices) keys += (keys.empty() ? "" : ", ") + k;
      report_.notes.push_back(who + ": " + std::to_string(traced.traces.size()) + " trace(s), one per alternative of " +
                              keys);
    }
    // A key only an alternative the configuration does not select reads need not be given: that trace's
    // value checks apply to what is given, not to what is missing.
    const ConfigTrace* running = nullptr;
    for (const ConfigTrace& t : traced.traces)
      if (selected(t)) running = &t;
    // In source order, not read order: the arguments of one child<> call are evaluated in an order the
    // compilers choose differently (g++ from the last, clang++ from the first), and the report must not differ.
    std::vector<const config_use*> in_source_order;
    for (const auto& u : traced.uses) in_source_order.push_back(&u);
    std::stable_sort(in_source_order.begin(), in_source_order.end(), [](const config_use* a, const config_use* b) {
      return std::tuple(std::string_view(a->at.file), a->at.line, std::string_view(a->key)) <
             std::tuple(std::string_view(b->at.file), b->at.line, std::string_view(b->key));
    });
    for (const config_use* u : in_source_order) {
      const bool needed = reached_.count(s.info) != 0 &&
                          (running == nullptr || std::any_of(running->uses.begin(), running->uses.end(),
                                                             [&](const config_use& r) { return same_use(r, *u); }));
      use(s, *u, needed);
    }
    uses_ = nullptr;
  }

  static source_line first_choice_read(const ConfigTraces& traced) {
    const config_use* first = nullptr;
    for (const auto& u : traced.uses)
      if (u.read == config_read::choice && (first == nullptr || u.at.line < first->at.line)) first = &u;
    return first != nullptr ? first->at : no_source_line;
  }

  /// Whether trace `t` fixed each choice to what the configuration selects (given, or the choice's fallback):
  /// then it is the running tree.
  bool selected(const ConfigTrace& t) const {
    return std::all_of(t.choices.begin(), t.choices.end(), [&](const auto& kv) {
      if (const LaunchConfig::entry* e = in_.config.find(kv.first)) return e->value == kv.second;
      return std::any_of(t.uses.begin(), t.uses.end(), [&](const config_use& u) {
        return u.key == kv.first && u.read == config_read::choice && u.fallback == kv.second;
      });
    });
  }

  /// One read of the configuration: the key is given (or has a fallback), and its value is what the read says.
  /// `needed`: the task reaches the skill and its running tree reads the key (else only an alternative the
  /// configuration does not select does).
  void use(const RegisteredSkill& s, const config_use& u, bool needed) {
    read_keys_.insert(u.key);
    if (u.read == config_read::text) return;
    const std::string who = "compound skill '" + std::string(s.info->name) + "'";
    const LaunchConfig::entry* e = in_.config.find(u.key);
    if (e == nullptr && !u.fallback && !needed) return;
    if (e == nullptr && !u.fallback) {
      report_.error("config-missing", u.at.file, static_cast<int>(u.at.line),
                    who + " reads configuration '" + u.key + "' (" + what_read(u) +
                        "), which is not given and has no fallback: give it in the --config-file or as --config " +
                        u.key + "=VALUE");
      return;
    }
    const std::string value = e != nullptr ? e->value : *u.fallback;
    const Given g = given_for(in_.config, u.key, u.at);
    const std::string head = "configuration '" + u.key + "' is ";
    const std::string tail = " (" + g.text + "; " + who + " reads it as " + what_read(u) + " at " + place(u.at) + ")";
    const auto error = [&](const std::string& why) {
      report_.error("configured-value", g.file, g.line, head + why + tail);
    };
    switch (u.read) {
      case config_read::choice:
        if (std::find(u.alternatives.begin(), u.alternatives.end(), value) == u.alternatives.end())
          error("\"" + value + "\", which is not one of its alternatives");
        return;
      case config_read::literal: {
        if (const std::string why = literal_problem(value, std::string(u.type->iri)); !why.empty()) {
          error("\"" + value + "\", which " + why);
          return;
        }
        if (!u.min && !u.max) return;
        char* end = nullptr;
        const double x = std::strtod(value.c_str(), &end);
        if (end == value.c_str() || *end != '\0' || !std::isfinite(x))
          error("\"" + value + "\", which is not a finite number");
        else if ((u.min && x < *u.min) || (u.max && x > *u.max))
          error(value + ", outside " + bounds(u));
        return;
      }
      case config_read::element: {
        if (!can_check_values()) return;
        const std::string iri = in_.scene->expand(value);
        const Element* el = iri.empty() ? nullptr : in_.scene->find(iri);
        if (el == nullptr)
          error(value + ", which is not in the scene" + (iri.empty() && !value.empty() ? " (unknown prefix)" : ""));
        else if (!in_.scene->is_a(*el, std::string(u.type->iri)))
          error(value + ", a " + in_.scene->curie(el->type) + ", not a " + std::string(u.type->curie));
        return;
      }
      case config_read::term: {
        if (!can_check_values()) return;
        const bool is_class = u.type->iri == class_term::iri;
        const std::string iri = in_.scene->expand(value);
        if ((is_class ? in_.loaded->classes.count(iri) : in_.loaded->properties.count(iri)) == 0)
          error(value + ", which the ontology does not declare as a " + (is_class ? "class" : "property"));
        return;
      }
      case config_read::text:
        return;
    }
  }

  static std::string bounds(const config_use& u) {
    const auto num = [](double d) {
      std::string t = std::to_string(d);
      t.erase(t.find_last_not_of('0') + 1);
      if (!t.empty() && t.back() == '.') t.pop_back();
      return t;
    };
    if (u.min && u.max) return num(*u.min) + ".." + num(*u.max);
    return u.min ? "at least " + num(*u.min) : "at most " + num(*u.max);
  }

  /// The configured values of a tree's children against the child parameters they are bound to (a class can
  /// be narrower than the one the read declared), and the children's term relations with what is known.
  void bound_values(const RegisteredSkill& s, const any_tree& t, const std::string& with) {
    const std::string who = "compound skill '" + std::string(s.info->name) + "'";
    for (const node_record& n : t.nodes) {
      if (n.kind != node_kind::skill || n.skill == nullptr) continue;
      const skill_info& child = *n.skill;
      Binding values(child.param_count);
      ValueSite site{who + ", child '" + std::string(child.name) + "': ", std::vector<std::string>(child.param_count),
                     n.at.file, static_cast<int>(n.at.line)};
      bool configured = false;
      for (int i = 0; i < n.binding_count; ++i) {
        const binding_record& b = t.bindings[static_cast<std::size_t>(n.first_binding + i)];
        const int p = b.child_index;
        if (p < 0) continue;  // reported by the tree rules
        const auto pi = static_cast<std::size_t>(p);
        if (b.kind == binding_kind::specify_term && b.term != nullptr) values[pi] = std::string(b.term->iri);
        if (b.config_key.empty() || b.element.empty()) continue;
        configured = true;
        const std::string key(b.config_key);
        const Given g = given_for(in_.config, key, b.at);
        site.given[pi] = " (configuration '" + key + "', " + g.text + ")";
        if (site.file == n.at.file && g.file != n.at.file) {
          site.file = g.file;
          site.line = g.line;
        }
        const param_record& cp = child.params[pi];
        const std::string value(b.element);
        values[pi] = cp.type == param_type::literal ? value : in_.scene->expand(value);
        if (cp.type != param_type::element || declared_within(key, cp.cls)) continue;  // checked as read
        const Element* el = in_.scene->find(values[pi]);
        if (el != nullptr && !in_.scene->is_a(*el, std::string(cp.cls->iri)))
          add({Severity::error, "configured-value", g.file, g.line,
               "configuration '" + key + "' is " + value + ", a " + in_.scene->curie(el->type) + " (" + g.text + "); " +
                   who + " binds it to '" + std::string(child.name) + "' parameter '" + std::string(cp.name) + "' (" +
                   place(b.at) + "), which needs a " + std::string(cp.cls->curie)},
              with);
      }
      if (!configured) continue;
      Report found;
      check_term_relations(child, values, *in_.loaded, *in_.scene, site, found);
      for (auto& p : found.problems) add(std::move(p), with);
    }
  }

  /// Whether every element read of `key` declares `cls` or a subclass: the read's check covers the binding.
  bool declared_within(const std::string& key, const class_node* cls) const {
    bool any = false;
    for (const auto& u : *uses_)
      if (u.key == key && u.read == config_read::element) {
        if (!is_subclass(u.type, cls)) return false;
        any = true;
      }
    return any;
  }

  /// Keys given that no configured skill reads: usually a misspelt key, which would leave a fallback in force.
  void unread_keys() {
    std::set<std::string> seen;
    const std::vector<std::string> known(read_keys_.begin(), read_keys_.end());
    const auto& entries = in_.config.entries();
    for (auto it = entries.rbegin(); it != entries.rend(); ++it) {
      if (read_keys_.count(it->key) != 0 || !seen.insert(it->key).second) continue;
      const std::string close = closest_name(it->key, known);
      report_.warning("config-unused", it->from.file.empty() ? "--config" : it->from.file, it->from.line,
                      "configuration '" + it->key + "' is read by no skill" +
                          (close.empty() ? std::string() : "; did you mean '" + close + "'?"));
    }
  }
};

}  // namespace

void check_configured_trees(const LaunchInputs& in, const LaunchTrees& trees, Report& report) {
  if (in.skills == nullptr) return;
  ConfigChecker(in, trees, report).run();
}

}  // namespace ezs::runtime
