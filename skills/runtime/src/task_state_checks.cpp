// The task's state followed from the scene: each skill of the task, where it first starts, against what the
// scene holds and what the skills the task runs before it can have changed (task_state_checks.hpp).
//
// What a skill can change is read as SkiROS2's descriptions model a skill: it acts on the elements its
// parameters are bound to. A compound acts through its tree's skills: where the launch knows the one tree it runs,
// that tree is followed child by child, each child's pre-conditions checked in turn; a tree built at start counts
// as one skill acting on every element of its launch traces. A parameter the task
// binds is that element; one without a value yet (inferred, grounded as the skill starts) is any element of its
// class. A relation between two elements can then only have been made or broken by a skill that acts on both,
// and a data value only by one that acts on its element. What the skill's post-conditions say is part of this:
// they are over its parameters. A skill that nothing runs before is certain to fail (an error); after other skills
// it fails as far as their parameters tell (a warning). Only what fails the task is reported: a skill whose failure
// fails every processor above it (sequence, sequence_star, parallel_ff, retry_on_fail), not one a selector, a
// parallel_fs or a no_fail may recover from or skip.

#include "ezskiros/runtime/task_state_checks.hpp"

#include <algorithm>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include <ezskiros/dsl/condition_text.hpp>

#include "ezskiros/ontology/limits.hpp"

#include "ezskiros/runtime/child_binding.hpp"

namespace ezs::runtime {

namespace {

constexpr int kMaxDepth = 64;  // compound skills within compound skills; a cycle is refused before (compound-cycle)

/// `values` with "?" and the parameter's class IRI for each element parameter without a value: what the skill
/// acts on, as far as the launch knows. A child bound to such a value (by a remap, or by name) gets it as it is:
/// the parent grounds it, as an element of the parent's class.
Binding acting_values(const skill_info& skill, Binding values) {
  values.resize(skill.param_count);
  for (std::size_t p = 0; p < skill.param_count; ++p) {
    const param_record& param = skill.params[p];
    if (param.type == param_type::element && values[p].empty())
      values[p] = "?" + (param.cls != nullptr ? std::string(param.cls->iri) : std::string());
  }
  return values;
}

/// The elements the skills added so far may have acted on: each an element IRI, or "?" and a class IRI for any
/// element of that class, numbered as they are first seen.
class ActedOn {
 public:
  ActedOn(const LaunchTrees& trees, const WorldModel& world) : trees_(trees), world_(world) {}

  [[nodiscard]] bool empty() const { return !anything_ && elements_.empty(); }
  /// A skill that may act on anything: one of unknown name, or a compound whose tree is not known at launch.
  void anything() { anything_ = true; }
  /// Whether the pairs reached ontology::limits::task_state_pairs: the skills after were taken to act on anything.
  [[nodiscard]] bool cut() const { return cut_; }

  /// A skill as it runs, with acting_values; `with_tree`: and the skills of its tree, as one (a compound whose
  /// tree is not followed child by child).
  void add(const skill_info& skill, const Binding& values, bool with_tree) {
    if (anything_) return;
    std::string key(reinterpret_cast<const char*>(&skill), sizeof &skill);
    key += with_tree ? 't' : 'o';
    for (const std::string& v : values) key += '\0' + v;
    if (!seen_.insert(key).second) return;  // the same skill on the same elements: nothing new
    std::vector<std::string> names;
    collect(skill, values, with_tree ? 0 : kMaxDepth, names);
    std::vector<std::uint32_t> items;
    items.reserve(names.size());
    for (const std::string& n : names) items.push_back(id(n));
    std::sort(items.begin(), items.end());
    items.erase(std::unique(items.begin(), items.end()), items.end());
    // Each pair is work (a relation between them is one a skill may have set): bounded, so that a task of many
    // skills over many elements cannot make the launch slow.
    const std::size_t work = items.size() * (items.size() + 1) / 2;
    if (work > ontology::limits::task_state_pairs - pairs_seen_) {
      cut_ = anything_ = true;
      return;
    }
    pairs_seen_ += work;
    for (std::size_t i = 0; i < items.size(); ++i) {
      elements_.insert(items[i]);
      for (std::size_t j = i; j < items.size(); ++j) pairs_.insert(pair_key(items[i], items[j]));
    }
  }

  /// Whether one skill may have acted on both `a` and `b` (element IRIs).
  [[nodiscard]] bool both(const std::string& a, const std::string& b) const {
    if (anything_) return true;
    const std::vector<std::uint32_t> as = as_items(a), bs = as_items(b);
    for (const std::uint32_t x : as)
      for (const std::uint32_t y : bs)
        if (pairs_.count(x < y ? pair_key(x, y) : pair_key(y, x)) != 0) return true;
    return false;
  }
  /// Whether a skill may have acted on `a`.
  [[nodiscard]] bool one(const std::string& a) const {
    if (anything_) return true;
    for (const std::uint32_t x : as_items(a))
      if (elements_.count(x) != 0) return true;
    return false;
  }

 private:
  const LaunchTrees& trees_;
  const WorldModel& world_;
  bool anything_ = false;
  bool cut_ = false;
  std::size_t pairs_seen_ = 0;
  std::unordered_set<std::string> seen_;
  std::unordered_map<std::string, std::uint32_t> ids_;
  std::vector<std::pair<std::uint32_t, std::string>> classes_;  // the "?" items: their number and class IRI
  std::unordered_set<std::uint32_t> elements_;
  std::unordered_set<std::uint64_t> pairs_;  // two numbers, the lesser in the high half

  static std::uint64_t pair_key(std::uint32_t lesser, std::uint32_t greater) {
    return (std::uint64_t{lesser} << 32) | greater;
  }
  std::uint32_t id(const std::string& name) {
    const auto [it, added] = ids_.emplace(name, static_cast<std::uint32_t>(ids_.size()));
    if (added && name[0] == '?') classes_.emplace_back(it->second, name.substr(1));
    return it->second;
  }

  /// `values`: acting_values. `depth` kMaxDepth: the skill's own parameters only.
  void collect(const skill_info& skill, const Binding& given, int depth, std::vector<std::string>& items) {
    const Binding values = acting_values(skill, given);
    for (std::size_t p = 0; p < skill.param_count; ++p)
      if (skill.params[p].type == param_type::element) items.push_back(values[p]);
    if (depth >= kMaxDepth) return;
    const StartCompound* start = trees_.start_of(&skill);
    if (start != nullptr && (start->cut || std::any_of(start->traces.begin(), start->traces.end(),
                                                       [](const StartTrace& t) { return !t.failure.empty(); })))
      anything_ = true;  // a tree the launch did not see whole
    const std::vector<const any_tree*> subtrees = trees_.trees_of(&skill);
    if (!subtrees.empty() && depth + 1 >= kMaxDepth) anything_ = true;
    const ParentValues parent{skill.params, skill.param_count, &values, nullptr};
    for (const any_tree* t : subtrees)
      for (const node_record& n : t->nodes) {
        if (n.kind != node_kind::skill) continue;
        if (n.skill == nullptr) {
          anything_ = true;
          continue;
        }
        const binding_record* b =
            n.binding_count > 0 ? &t->bindings[static_cast<std::size_t>(n.first_binding)] : nullptr;
        collect(*n.skill, bind_from_parent(*n.skill, b, n.binding_count, parent, world_), depth + 1, items);
      }
  }

  /// `iri` as the items that may stand for it: itself, and each "?" item of a class it is an element of.
  [[nodiscard]] std::vector<std::uint32_t> as_items(const std::string& iri) const {
    std::vector<std::uint32_t> out;
    if (const auto it = ids_.find(iri); it != ids_.end()) out.push_back(it->second);
    const Element* e = world_.find(iri);
    for (const auto& [number, cls] : classes_)
      if (cls.empty() || (e != nullptr && world_.is_a(*e, cls))) out.push_back(number);
    return out;
  }
};

bool fails_its_parent(node_kind k) {
  return k == node_kind::sequence || k == node_kind::sequence_star || k == node_kind::parallel_ff ||
         k == node_kind::retry_on_fail;
}

class StateWalk {
 public:
  StateWalk(const LaunchInputs& in, const LaunchTrees& trees, const std::vector<std::optional<Binding>>& bindings,
            Report& report, StartedSkills* started)
      : world_(*in.scene),
        trees_(trees),
        nodes_(trees.task->records.nodes),
        file_(trees.task->file),
        bindings_(bindings),
        report_(report),
        started_(started),
        acted_(trees, world_) {}

  /// Task node `i` and what is below it, in the order the task first starts them; `certain`: a failure as it
  /// starts fails the task.
  void visit(int i, bool certain) {
    const node_record& n = nodes_[static_cast<std::size_t>(i)];
    if (n.kind == node_kind::skill) {
      if (n.skill == nullptr) {
        acted_.anything();
        return;
      }
      const std::optional<Binding>& values = bindings_[static_cast<std::size_t>(i)];
      const Binding known = values ? *values : Binding(n.skill->param_count);
      line_ = static_cast<int>(n.at.line);
      follow(*n.skill, known, acting_values(*n.skill, known), certain && values.has_value(),
             "skill '" + std::string(n.skill->name) + "'", 0);
      return;
    }
    for (int c = n.first_child; c >= 0; c = nodes_[static_cast<std::size_t>(c)].next_sibling)
      visit(c, certain && fails_its_parent(n.kind));
  }

  /// Where the skills' pairs reached their limit, a note: the skills from there on were not followed.
  void note_cut() {
    if (cut_line_ == 0) return;
    report_.notes.push_back("the task's state is followed up to " + file_ + ":" + std::to_string(cut_line_) +
                            ": its skills act on more than " + std::to_string(ontology::limits::task_state_pairs) +
                            " pairs of elements; those from there on are not checked for unmet-pre-condition (" +
                            ontology::limits::limit_text(ontology::limits::task_state_pairs) + ")");
  }

 private:
  const WorldModel& world_;
  const LaunchTrees& trees_;
  const std::vector<node_record>& nodes_;
  const std::string& file_;
  const std::vector<std::optional<Binding>>& bindings_;
  Report& report_;
  StartedSkills* started_;
  ActedOn acted_;
  int line_ = 0;  // the task node being followed: every finding below it is reported at its line
  int cut_line_ = 0;
  std::unordered_set<std::string> kept_;  // the skills kept in started_, with their values

  /// `s` on `known` in started_, the first time it starts on them.
  void keep(const skill_info& s, const Binding& known, const std::string& who) {
    if (started_ == nullptr || started_->cut) return;
    std::string key(reinterpret_cast<const char*>(&s), sizeof &s);
    for (const std::string& v : known) key += '\0' + v;
    if (!kept_.insert(std::move(key)).second) return;
    if (started_->skills.size() == ontology::limits::started_skills) {
      started_->cut = true;
      return;
    }
    started_->skills.push_back({&s, known, line_, who});
  }

  /// Skill `s` as it starts with `known` (the values the launch knows, "" for the others) and `acting`
  /// (acting_values), then, where the launch knows the one tree it runs (expand(), or expand(config) with the
  /// launch's configuration), that tree's skills one by one: a compound acts only through them.
  void follow(const skill_info& s, const Binding& known, const Binding& acting, bool certain, const std::string& who,
              int depth) {
    keep(s, known, who);
    if (certain) check(s, known, who);
    const any_tree* tree = trees_.tree_of(&s);
    if (tree == nullptr || tree->nodes.empty() || depth + 1 >= kMaxDepth) {
      acted_.add(s, acting, /*with_tree=*/true);  // a primitive, or a tree built at start: as one
    } else {
      // ParamOptions.Lock writes on the compound's own parameters as it starts.
      for (std::size_t p = 0; p < s.param_count; ++p)
        if ((s.params[p].options & option_lock) != 0) {
          acted_.add(s, acting, /*with_tree=*/false);
          break;
        }
      walk_tree(s, *tree, 0, known, acting, certain, who, depth);
    }
    if (acted_.cut() && cut_line_ == 0) cut_line_ = line_;
  }

  void walk_tree(const skill_info& s, const any_tree& t, int i, const Binding& known, const Binding& acting,
                 bool certain, const std::string& who, int depth) {
    const node_record& n = t.nodes[static_cast<std::size_t>(i)];
    if (n.kind == node_kind::skill) {
      if (n.skill == nullptr) {
        acted_.anything();
        return;
      }
      const binding_record* b = n.binding_count > 0 ? &t.bindings[static_cast<std::size_t>(n.first_binding)] : nullptr;
      const Binding child_known =
          bind_from_parent(*n.skill, b, n.binding_count, {s.params, s.param_count, &known, nullptr}, world_);
      const Binding child_acting = acting_values(
          *n.skill,
          bind_from_parent(*n.skill, b, n.binding_count, {s.params, s.param_count, &acting, nullptr}, world_));
      follow(*n.skill, child_known, child_acting, certain,
             who + ", its child '" + std::string(n.skill->name) + "' (line " + std::to_string(n.at.line) + ")",
             depth + 1);
      return;
    }
    for (int c = n.first_child; c >= 0; c = t.nodes[static_cast<std::size_t>(c)].next_sibling)
      walk_tree(s, t, c, known, acting, certain && fails_its_parent(n.kind), who, depth);
  }

  void check(const skill_info& s, const Binding& values, const std::string& who) {
    const condition_record* pre = s.sets[0];
    for (std::size_t i = 0; i < s.set_sizes[0]; ++i) {
      const condition_record& c = pre[i];
      if (c.kind == condition_kind::any_of) {
        i += c.alternatives;
        continue;  // a choice: what an earlier skill did to any alternative may make it hold
      }
      const bool relation = c.kind == condition_kind::relation;
      if (!relation && c.kind != condition_kind::data && c.kind != condition_kind::has_property) continue;
      if (evaluate(world_, pre, i, values) != Truth::no) continue;
      const std::string& subject = values[static_cast<std::size_t>(c.subject)];
      // An element the scene does not have is reported where it is named (missing-element, configured-value).
      if (world_.find(subject) == nullptr ||
          (relation && world_.find(values[static_cast<std::size_t>(c.object)]) == nullptr))
        continue;
      const bool first = acted_.empty();
      if (relation ? acted_.both(subject, values[static_cast<std::size_t>(c.object)]) : acted_.one(subject)) continue;
      std::string message = who + ": pre-condition " + condition_text(c, s.params, s.param_count) + " (line " +
                            std::to_string(c.at.line) + ") does not hold in the scene (" +
                            std::string(s.params[c.subject].name) + " is " + world_.curie(subject);
      if (relation)
        message += ", " + std::string(s.params[c.object].name) + " is " +
                   world_.curie(values[static_cast<std::size_t>(c.object)]);
      message += ")";
      // Nothing ran before it: the world is the scene. Otherwise a skill's implementation may do more than its
      // parameters say (a perception that adds what it saw), which the launch cannot see: a warning.
      if (first)
        report_.error("unmet-pre-condition", file_, line_,
                      message + ", and no skill starts before it: the task fails as it starts");
      else
        report_.warning("unmet-pre-condition", file_, line_,
                        message + ", and no skill the task runs before it acts on " +
                            (relation ? "both" : "that element") + ": it would fail as it starts");
    }
  }
};

}  // namespace

void check_task_state(const LaunchInputs& in, const LaunchTrees& trees,
                      const std::vector<std::optional<Binding>>& bindings, Report& report, StartedSkills* started) {
  if (in.scene == nullptr || !trees.task || !trees.runnable || trees.task->records.nodes.empty()) return;
  StateWalk walk(in, trees, bindings, report, started);
  walk.visit(0, true);
  walk.note_cut();
}

}  // namespace ezs::runtime
