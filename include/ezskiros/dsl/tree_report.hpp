// The tree rules at launch: messages for what tree_rules.hpp finds in a compound skill's tree (an
// `expand(const LaunchConfig&)` trace, or a task file's tree), and the tree as a run-time value.
#pragma once

#include <string>
#include <vector>

#include <ezskiros/dsl/child_checks.hpp>
#include <ezskiros/dsl/description_report.hpp>
#include <ezskiros/dsl/launch_tree.hpp>
#include <ezskiros/dsl/tree_rules.hpp>

namespace ezs {

/// The tree of compound skill S at run time: `expand()` or, if its tree depends on launch configuration,
/// `expand(config)`. Empty for a primitive skill.
template <skill_description S>
any_tree tree_of(const LaunchConfig& config = {}) {
  S skill;
  if constexpr (static_compound<S>)
    return any_tree(skill.expand());
  else if constexpr (configured_compound<S>)
    return any_tree(skill.expand(config));
  else
    return {};
}

/// Collects the findings of the tree rules as messages naming the parent, the child and the parameter.
class tree_reporter {
 public:
  /// `parent_kind` is "skill" for a compound skill's tree, "task" for a task file's.
  tree_reporter(std::string_view parent_name, const description_view& parent, const tree_view& t,
                std::string_view parent_kind = "skill")
      : parent_name_(parent_name), parent_kind_(parent_kind), parent_(parent), tree_(t) {}

  void unknown_child_param(int node, int binding) {
    const node_record& n = tree_.nodes[node];
    const binding_record& b = tree_.bindings[n.first_binding + binding];
    std::string all;
    for (std::size_t i = 0; i < n.skill->param_count; ++i)
      all += (i ? ", " : "") + std::string(n.skill->params[i].name);
    const int closest = detail::closest_param(*n.skill, b.child_param);
    add("unknown-child-parameter", b.at,
        where(node) + "has no parameter '" + std::string(b.child_param) + "'" +
            (closest >= 0 ? " (did you mean '" + std::string(n.skill->params[closest].name) + "'?)" : "") +
            "; its parameters: " + all);
  }
  void unset_key(int node, int closest_node, int closest_param) {
    const binding_record& b = tree_.bindings[tree_.nodes[node].first_binding];
    const std::string did_you_mean = closest_node >= 0
                                         ? " (did you mean '" + name(closest_node, closest_param) + "' of child '" +
                                               std::string(tree_.nodes[closest_node].skill->name) + "'?)"
                                         : "";
    add("unset-key", b.at,
        std::string(parent_kind_) + " '" + std::string(parent_name_) + "': unset<\"" + std::string(b.child_param) +
            "\"> names no parameter of an earlier child" + did_you_mean + "; nothing was set under that key");
  }
  void bound_twice(int node, int p) {
    add("bound-twice", at(node), where(node) + "parameter '" + name(node, p) + "' is remapped or specified twice");
  }
  void remap_clash(int node, int p) {
    add("remap-clash", at(node),
        where(node) + "parameter '" + name(node, p) +
            "' and a remapped parameter would both bind the same parent parameter (remaps apply together)");
  }
  void unprovided(int node, int p) {
    const int close = detail::similar_param(parent_, tree_.nodes[node].skill->params[p].name);
    add("unprovided-parameter", at(node),
        where(node) + "required parameter '" + name(node, p) + "' is not provided: the " + std::string(parent_kind_) +
            " has no parameter of that name" +
            (close >= 0 ? " (did you mean '" + std::string(parent_.params[close].name) + "'?)" : "") +
            ", and no remap, specify or earlier sibling provides it");
  }
  void incompatible(int node, int p, int parent_param) {
    const node_record& n = tree_.nodes[node];
    add("incompatible-classes", at(node),
        where(node) + "parameter '" + name(node, p) + "' (" + std::string(n.skill->params[p].cls->curie) +
            ") is bound to the " + std::string(parent_kind_) + "'s '" + std::string(parent_.params[parent_param].name) +
            "' (" + std::string(parent_.params[parent_param].cls->curie) + "); no element can be both");
  }
  void sibling_contradiction(int node, int p, int earlier, int pre, int post) {
    const node_record& n = tree_.nodes[node];
    const node_record& e = tree_.nodes[earlier];
    add("sibling-contradiction", at(node),
        where(node) + "pre-condition " + std::to_string(pre + 1) + " (on '" + name(node, p) + "', line " +
            std::to_string(n.skill->sets[0][pre].at.line) + ") contradicts post-condition " + std::to_string(post + 1) +
            " of the earlier sibling '" + std::string(e.skill->name) + "' (line " +
            std::to_string(e.skill->sets[2][post].at.line) + ")");
  }

  [[nodiscard]] const std::vector<description_problem>& problems() const { return problems_; }

 protected:
  /// The tree the rules run on, for a reporter that says more about it (a task's: which arguments name one
  /// element).
  [[nodiscard]] const tree_view& tree() const { return tree_; }

 private:
  std::string_view parent_name_;
  std::string_view parent_kind_;
  const description_view& parent_;
  const tree_view& tree_;
  std::vector<description_problem> problems_;

  std::string where(int node) const {
    return std::string(parent_kind_) + " '" + std::string(parent_name_) + "': child '" +
           std::string(tree_.nodes[node].skill->name) + "' ";
  }
  std::string name(int node, int p) const { return std::string(tree_.nodes[node].skill->params[p].name); }
  source_line at(int node) const { return tree_.nodes[node].at; }
  void add(const char* code, source_line where_at, std::string message) {
    problems_.push_back(
        {code, where_at.file, where_at.line, std::move(message) + " [docs/troubleshooting.md#" + code + "]"});
  }
};

/// Runs every tree rule on a compound skill's tree, as the compiler does for `expand() const`.
inline std::vector<description_problem> check_tree(const skill_info& parent, const tree_view& t) {
  const description_view view = parent.view();
  tree_reporter report(parent.name, view, t);
  rules::tree(view, t, report);
  return report.problems();
}

}  // namespace ezs
