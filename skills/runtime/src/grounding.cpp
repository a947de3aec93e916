#include "ezskiros/runtime/grounding.hpp"

#include <algorithm>
#include <optional>

#include "ezskiros/runtime/literals.hpp"

namespace ezs::runtime {

namespace {

class Grounder {
 public:
  Grounder(const skill_info& s, const WorldModel& w, bool state_conditions)
      : skill_(s), world_(w), pre_(s.sets[0]), n_pre_(s.set_sizes[0]) {
    auto inferred = [&](int p) { return p >= 0 && s.params[p].kind == param_kind::inferred; };
    for (std::size_t i = 0; i < n_pre_; ++i) {
      bool involves = inferred(pre_[i].subject) || inferred(pre_[i].object);
      if (pre_[i].kind == condition_kind::any_of)
        for (std::size_t k = 1; k <= pre_[i].alternatives; ++k)
          involves |= inferred(pre_[i + k].subject) || inferred(pre_[i + k].object);
      if (state_conditions || involves) top_level_.push_back(i);
      if (pre_[i].kind == condition_kind::any_of) i += pre_[i].alternatives;
    }
  }

  bool search(Binding& b) {
    // The unbound inferred parameter with the fewest candidates, among those a relation links to a bound
    // parameter; a parameter linked to none (all elements of its class) only when no other is left.
    int best = -1;
    std::vector<std::string> best_candidates;
    int best_empty_by = -1;
    for (int pass = 0; pass < 2 && best < 0; ++pass) {
      for (std::size_t p = 0; p < skill_.param_count; ++p) {
        if (skill_.params[p].kind != param_kind::inferred || !b[p].empty()) continue;
        if ((pass == 0) != linked(static_cast<int>(p), b)) continue;
        int empty_by = -1;
        std::vector<std::string> c = candidates(static_cast<int>(p), b, empty_by);
        if (best < 0 || c.size() < best_candidates.size()) {
          best = static_cast<int>(p);
          best_candidates = std::move(c);
          best_empty_by = empty_by;
        }
        if (best_candidates.empty()) break;
      }
    }
    if (best < 0) return true;  // every inferred parameter is bound, and no condition failed on the way
    if (best_candidates.empty()) return fail(best, best_empty_by);
    int last_rejection = -1;
    for (const auto& c : best_candidates) {
      b[static_cast<std::size_t>(best)] = c;
      const int rejected_by = first_false(b);
      if (rejected_by < 0 && search(b)) return true;
      if (rejected_by >= 0) last_rejection = rejected_by;
    }
    b[static_cast<std::size_t>(best)].clear();
    if (failed_param_ < 0) fail(best, last_rejection);
    return false;
  }

  int failed_param_ = -1;
  int failed_condition_ = -1;
  mutable bool by_class_ = false;  // the failing relation found elements, all of another class

 private:
  const skill_info& skill_;
  const WorldModel& world_;
  const condition_record* pre_;
  std::size_t n_pre_;
  std::vector<std::size_t> top_level_;

  bool fail(int p, int condition) {
    if (failed_param_ < 0) {
      failed_param_ = p;
      failed_condition_ = condition;
    }
    return false;
  }

  /// A positive relation of the pre-conditions links `p` to a bound parameter.
  bool linked(int p, const Binding& b) const {
    for (std::size_t i : top_level_) {
      const condition_record& c = pre_[i];
      if (c.kind != condition_kind::relation || !c.positive) continue;
      if (c.subject == p && c.object >= 0 && !b[static_cast<std::size_t>(c.object)].empty()) return true;
      if (c.object == p && c.subject >= 0 && !b[static_cast<std::size_t>(c.subject)].empty()) return true;
    }
    return false;
  }

  /// The first top-level pre-condition that is false with this binding.
  int first_false(const Binding& b) const {
    for (std::size_t i : top_level_)
      if (evaluate(world_, pre_, i, b) == Truth::no) return static_cast<int>(i);
    return -1;
  }

  /// Elements the positive relations of the pre-conditions allow for `p`, given the bound parameters; all
  /// elements of its class when no relation links it to a bound one. `empty_by`: the relation that left none.
  std::vector<std::string> candidates(int p, const Binding& b, int& empty_by) const {
    const std::string cls(skill_.params[p].cls->iri);
    std::optional<std::vector<std::string>> set;
    int last_relation = -1;
    for (std::size_t i : top_level_) {
      const condition_record& c = pre_[i];
      if (c.kind != condition_kind::relation || !c.positive) continue;
      std::vector<std::string> found;
      if (c.subject == p && c.object >= 0 && !b[static_cast<std::size_t>(c.object)].empty())
        found = world_.subjects(std::string(c.property->iri), b[static_cast<std::size_t>(c.object)]);
      else if (c.object == p && c.subject >= 0 && !b[static_cast<std::size_t>(c.subject)].empty())
        found = world_.objects(b[static_cast<std::size_t>(c.subject)], std::string(c.property->iri));
      else
        continue;
      last_relation = static_cast<int>(i);
      if (!set) {
        set = std::move(found);
      } else {
        std::vector<std::string> both;
        std::set_intersection(set->begin(), set->end(), found.begin(), found.end(), std::back_inserter(both));
        set = std::move(both);
      }
      if (set->empty() && empty_by < 0) empty_by = static_cast<int>(i);
    }
    std::vector<std::string> out;
    if (!set) {
      for (const Element* e : world_.of_class(cls)) out.push_back(e->id);
      return out;
    }
    for (const auto& id : *set) {
      const Element* e = world_.find(id);
      if (e != nullptr && world_.is_a(*e, cls)) out.push_back(id);
    }
    if (out.empty() && !set->empty() && empty_by < 0) {
      empty_by = last_relation;  // related elements exist, of another class
      by_class_ = true;
    }
    return out;
  }
};

}  // namespace

namespace {
/// The parameters nobody bound that have a value anyway: a default (EZS_REQUIRED(Type, Name, value)), or the
/// robot (EZS_ROBOT), which is the one element of its class in the world model. Empty, or why not.
std::string bind_defaults_and_robot(const skill_info& skill, const WorldModel& world, Binding& b) {
  for (std::size_t p = 0; p < skill.param_count; ++p) {
    const param_record& r = skill.params[p];
    if (!b[p].empty()) continue;
    if (r.has_default)
      b[p] = r.default_term != nullptr ? std::string(r.default_term->iri) : literal_text(r.default_literal);
    if (r.kind != param_kind::robot) continue;
    const std::vector<const Element*> robots = world.of_class(std::string(r.cls->iri));
    if (robots.size() == 1) {
      b[p] = robots.front()->id;
      continue;
    }
    std::string why = "robot parameter '" + std::string(r.name) + "': the world model has ";
    if (robots.empty()) return why + "no " + std::string(r.cls->curie) + " for the skill manager to run";
    why += std::to_string(robots.size()) + " elements of class " + std::string(r.cls->curie) + " (";
    for (std::size_t i = 0; i < robots.size(); ++i) why += (i > 0 ? ", " : "") + world.curie(robots[i]->id);
    return why + "), and the skill manager runs one robot";
  }
  return {};
}
}  // namespace

GroundingResult ground(const skill_info& skill, const WorldModel& world, Binding bound, bool state_conditions) {
  GroundingResult r;
  bound.resize(skill.param_count);
  r.message = bind_defaults_and_robot(skill, world, bound);
  if (!r.message.empty()) return r;
  Grounder g(skill, world, state_conditions);
  // Conditions over the bound parameters alone must hold before anything is inferred.
  if (const int i = state_conditions ? first_false(world, skill.sets[0], skill.set_sizes[0], bound) : -1; i >= 0) {
    r.failed_condition = i;
    r.message = "pre-condition " + condition_text(skill.sets[0][i], skill.params, skill.param_count) + " (line " +
                std::to_string(skill.sets[0][i].at.line) + ") does not hold";
    return r;
  }
  r.ok = g.search(bound);
  if (r.ok) {
    r.binding = std::move(bound);
    return r;
  }
  r.failed_param = g.failed_param_;
  r.failed_condition = g.failed_condition_;
  const param_record& p = skill.params[r.failed_param];
  const std::string what = "no " + std::string(p.cls->curie) + " for inferred parameter '" + std::string(p.name) + "'";
  if (r.failed_condition >= 0) {
    const condition_record& c = skill.sets[0][r.failed_condition];
    r.message = what + " satisfies " + condition_text(c, skill.params, skill.param_count) + " (line " +
                std::to_string(c.at.line) + ")" +
                (g.by_class_ ? ": the elements it relates to are of other classes" : "");
  } else {
    r.message = what + ": the world model has no element of that class";
  }
  return r;
}

}  // namespace ezs::runtime
