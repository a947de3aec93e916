#include "ezskiros/runtime/sequence_restarts.hpp"

#include <set>
#include <vector>

#include <ezskiros/dsl/condition_text.hpp>
#include <ezskiros/dsl/tree_rules.hpp>

namespace ezs::runtime {

namespace {

std::string text(const skill_info& s, const condition_record& c) {
  return condition_text(c, s.params, s.param_count);
}

/// Whether condition `ca` of skill node `a` and `cb` of skill node `b` are one statement about the same elements,
/// polarity aside, in the parent's terms, as the sibling rule compares them; never where the parent leaves the
/// subject unbound (the sibling rule skips those as well).
bool same_in_parent(const description_view& parent, const tree_view& t, const node_record& a,
                    const condition_record& ca, const node_record& b, const condition_record& cb) {
  const condition_record x = rules::in_parent_terms(parent, t, a, ca);
  const condition_record y = rules::in_parent_terms(parent, t, b, cb);
  return x.subject != rules::kUnbound &&
         rules::same_statement_between(t, a, ca, x.subject, x.object, b, cb, y.subject, y.object);
}

/// The first top-level post-condition of skill node `by` that guarantees pre-condition `pre` of skill node `s`
/// false, or -1. The same node's conditions are compared as written; two nodes' in the parent's terms
/// (same_in_parent).
int contradicting_post(const description_view& parent, const tree_view& t, int s, const condition_record& pre, int by) {
  const skill_info& poster = *t.nodes[by].skill;
  int found = -1;
  rules::for_each_top_level(poster.sets[2], poster.set_sizes[2], [&](std::size_t j) {
    const condition_record& post = poster.sets[2][j];
    if (found >= 0 || post.from_option || rules::polarity(pre) == rules::polarity(post)) return;
    if (s == by ? rules::same_statement(pre, post) : same_in_parent(parent, t, t.nodes[s], pre, t.nodes[by], post))
      found = static_cast<int>(j);
  });
  return found;
}

/// The skill nodes whose post-conditions may hold on a tick the sequence starts its child `c` again, in the order
/// they run: the skill `s` that `c` runs; the skills of each later sibling that have run when it succeeds
/// (rules::for_each_leaf_in); of the last sibling, whose success ends the sequence, only those that finish while
/// another of its skills still runs: all but its last when it is a sequence or a sequence_star, else none (a
/// parallel's children may finish in any order).
std::vector<int> seen_by_restart(const tree_view& t, int c, int s) {
  std::vector<int> out{s};
  for (int later = t.nodes[c].next_sibling; later >= 0; later = t.nodes[later].next_sibling) {
    const bool last = t.nodes[later].next_sibling < 0;
    if (last && !rules::is_sequence(t.nodes[later].kind)) break;
    const std::size_t before = out.size();
    rules::for_each_leaf_in(t, later, [&](int leaf, bool ran) {
      if (ran && t.nodes[leaf].kind == node_kind::skill) out.push_back(leaf);
    });
    if (last && out.size() > before) out.pop_back();
  }
  return out;
}

/// Each top-level pre-condition of skill node `s`, which the child `c` of a reactive sequence runs, that `s` itself
/// or a skill after it (seen_by_restart) guarantees false: started again, `s` fails (sequence-restart, reported at
/// its line with the first such post-condition, once however many trees show it: `said`).
void contradicted_restart(const std::string& owner, const description_view& parent, const tree_view& t, int c, int s,
                          Report& report, std::set<std::string>& said) {
  const node_record& ns = t.nodes[s];
  const skill_info& k = *ns.skill;
  const std::vector<int> posters = seen_by_restart(t, c, s);
  rules::for_each_top_level(k.sets[0], k.set_sizes[0], [&](std::size_t i) {
    const condition_record& pre = k.sets[0][i];
    if (pre.from_option) return;
    for (const int by : posters) {
      const int post = contradicting_post(parent, t, s, pre, by);
      if (post < 0) continue;
      const node_record& nb = t.nodes[by];
      std::string message = owner + ": '" + std::string(k.name) +
                            "' is started again on every tick a later child of its sequence still runs (a "
                            "sequence is reactive), and needs " +
                            text(k, pre) +
                            (s == by ? " where its post-condition is "
                                     : " where the later skill '" + std::string(nb.skill->name) + "' (line " +
                                           std::to_string(nb.at.line) + ") posts ") +
                            text(*nb.skill, nb.skill->sets[2][post]) +
                            ": started again, it fails. For one action after another, use sequence_star";
      if (said.insert(std::string(ns.at.file) + ":" + std::to_string(ns.at.line) + message).second)
        report.warning("sequence-restart", std::string(ns.at.file), static_cast<int>(ns.at.line), std::move(message));
      return;
    }
  });
}

/// A reactive sequence starts its finished children again on every tick a later child still runs
/// (docs/processors.md#sequence). A child skill fails when started again where it needs, as it starts, the
/// opposite of what it posts, or of what a skill after it has posted by then (contradicted_restart). Reported once
/// however many trees (traces) show it. `alone`: no parallel above has another child, so a retry_on_fail under it
/// restarts its skill with nothing run in between (rules::skill_run_by). A child that is itself a processor is not
/// followed as the one started again: its later children may undo what its first one posts.
void restarted_children(const std::string& owner, const description_view& parent, const tree_view& t, int node,
                        bool alone, Report& report, std::set<std::string>& said) {
  const node_record& n = t.nodes[node];
  if (n.kind == node_kind::sequence)
    for (int c = n.first_child; c >= 0 && t.nodes[c].next_sibling >= 0; c = t.nodes[c].next_sibling) {
      if (const int s = rules::skill_run_by(t, c, alone); s >= 0)
        contradicted_restart(owner, parent, t, c, s, report, said);
    }
  for (int c = n.first_child; c >= 0; c = t.nodes[c].next_sibling)
    restarted_children(owner, parent, t, c, alone && !rules::ticks_children_together(t, n), report, said);
}

void restarted_children(const std::string& owner, const description_view& parent, const any_tree& tree, Report& report,
                        std::set<std::string>& said) {
  const tree_view t = tree.view();
  if (t.node_count != 0) restarted_children(owner, parent, t, 0, true, report, said);
}

}  // namespace

void check_sequence_restarts(const SkillRegistry& skills, const LaunchTrees& trees, Report& report) {
  for (const std::string& name : skills.names()) {
    const RegisteredSkill* r = skills.find(name);
    std::set<std::string> said;
    for (const any_tree* tree : trees.trees_of(r->info))
      restarted_children("compound skill '" + name + "'", r->info->view(), *tree, report, said);
  }
  // A task's parameters are remaps by index ($P); the rules need no records of them here.
  const description_view no_params{nullptr, 0, {nullptr, nullptr, nullptr}, {0, 0, 0}};
  std::set<std::string> said;
  if (trees.task) restarted_children("task '" + trees.task->name + "'", no_params, trees.task->records, report, said);
}

}  // namespace ezs::runtime
