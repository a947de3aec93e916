#include "ezskiros/runtime/description_warnings.hpp"

#include <set>

#include <ezskiros/dsl/condition_text.hpp>
#include <ezskiros/dsl/description_rules.hpp>
#include <ezskiros/dsl/tree_rules.hpp>

namespace ezs::runtime {

namespace {

const char* const kSetNames[] = {"pre", "hold", "post"};

std::string text(const skill_info& s, const condition_record& c) {
  return condition_text(c, s.params, s.param_count);
}

/// The same statement with the same polarity: what the contradiction rule compares, with equal verdicts.
bool same_condition(const condition_record& a, const condition_record& b) {
  return rules::same_statement(a, b) && rules::polarity(a) == rules::polarity(b);
}

void duplicates_and_pre_post(const skill_info& s, Report& report) {
  const std::string head = "skill '" + std::string(s.name) + "': ";
  for (int k = 0; k < 3; ++k)
    rules::for_each_top_level(s.sets[k], s.set_sizes[k], [&](std::size_t i) {
      rules::for_each_top_level(s.sets[k], i, [&](std::size_t j) {
        const condition_record& a = s.sets[k][j];
        const condition_record& b = s.sets[k][i];
        if (same_condition(a, b))
          report.warning("duplicate-condition", std::string(b.at.file), static_cast<int>(b.at.line),
                         head + kSetNames[k] + "-condition " + text(s, b) + " is written twice (first at line " +
                             std::to_string(a.at.line) + ")");
      });
    });
  rules::for_each_top_level(s.sets[2], s.set_sizes[2], [&](std::size_t i) {
    const condition_record& post = s.sets[2][i];
    rules::for_each_top_level(s.sets[0], s.set_sizes[0], [&](std::size_t j) {
      const condition_record& pre = s.sets[0][j];
      if (same_condition(pre, post) && !post.from_option)  // ezs::lock's "Idle" before and after is meant
        report.warning("pre-and-post", std::string(post.at.file), static_cast<int>(post.at.line),
                       head + text(s, post) + " is both a pre-condition (line " + std::to_string(pre.at.line) +
                           ") and a post-condition: a condition that holds throughout is a hold condition");
    });
  });
}

/// Whether a child of the tree can establish `post` (in the compound's parameters): a child's post-condition
/// says so, about the same parameters; or a child that declares no post-conditions at all (its effects are not
/// described, as wm_move_object's) is given every parameter the condition is about.
bool established(const skill_info& parent, const tree_view& t, const condition_record& post) {
  const description_view pv = parent.view();
  for (std::size_t n = 0; n < t.node_count; ++n) {
    const node_record& node = t.nodes[n];
    if (node.kind != node_kind::skill) continue;
    const skill_info& child = *node.skill;
    for (std::size_t q = 0; q < child.set_sizes[2]; ++q)
      if (same_condition(rules::in_parent_terms(pv, t, node, child.sets[2][q]), post)) return true;
    if (child.set_sizes[2] != 0) continue;
    bool subject = false, object = post.object < 0;
    for (std::size_t p = 0; p < child.param_count; ++p) {
      const int in_parent = rules::parent_of(pv, t, node, static_cast<int>(p));
      subject |= in_parent == post.subject;
      object |= in_parent == post.object;
    }
    if (subject && object) return true;
  }
  return false;
}

/// A tree a compound skill may run, and what a finding in it says it was found with (StartTrace::traced_with).
struct traced_tree {
  const any_tree* tree;
  std::string with;
};

/// Each of the compound's own post-conditions that one of its trees does not establish. Where only some traces
/// of a tree built at start leave it unestablished, the message names the first of them.
void unestablished_posts(const skill_info& s, const std::vector<traced_tree>& trees, Report& report) {
  if (trees.empty()) return;
  rules::for_each_top_level(s.sets[2], s.set_sizes[2], [&](std::size_t i) {
    const condition_record& post = s.sets[2][i];
    // What a parameter option adds is established by the skill manager or the option's own child skill.
    if (post.kind == condition_kind::any_of || post.subject < 0 || post.from_option) return;
    const traced_tree* first = nullptr;
    std::size_t missing = 0;
    for (const traced_tree& t : trees)
      if (!established(s, t.tree->view(), post)) {
        if (first == nullptr) first = &t;
        ++missing;
      }
    if (first == nullptr) return;
    report.warning("post-not-established", std::string(post.at.file), static_cast<int>(post.at.line),
                   "compound skill '" + std::string(s.name) +
                       "': no child of its tree establishes its post-condition " + text(s, post) +
                       " (no child's post-condition says so, and no child without post-conditions is given " +
                       (post.object >= 0 ? "both its parameters" : "its parameter") + ")" +
                       (missing == trees.size() ? std::string() : first->with));
  });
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

/// Each top-level pre-condition of skill node `s`, the child `c` of a reactive sequence runs, that `s` itself or a
/// later sibling but the last guarantees false: started again, `s` fails (sequence-restart, reported at its line
/// with the first such post-condition, once however many trees show it: `said`).
void contradicted_restart(const std::string& owner, const description_view& parent, const tree_view& t, int c, int s,
                          bool alone, Report& report, std::set<std::string>& said) {
  const node_record& ns = t.nodes[s];
  const skill_info& k = *ns.skill;
  rules::for_each_top_level(k.sets[0], k.set_sizes[0], [&](std::size_t i) {
    const condition_record& pre = k.sets[0][i];
    if (pre.from_option) return;
    for (int later = c; t.nodes[later].next_sibling >= 0; later = t.nodes[later].next_sibling) {
      const int by = rules::skill_run_by(t, later, alone);
      const int post = by >= 0 ? contradicting_post(parent, t, s, pre, by) : -1;
      if (post < 0) continue;
      const node_record& nb = t.nodes[by];
      std::string message = owner + ": '" + std::string(k.name) +
                            "' is started again on every tick a later child of its sequence still runs (a "
                            "sequence is reactive), and needs " +
                            text(k, pre) +
                            (s == by ? " where its post-condition is "
                                     : " where the later child '" + std::string(nb.skill->name) + "' (line " +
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
/// opposite of what it posts, or of what a later child that has succeeded posts (any but the last: when the last
/// succeeds, so does the sequence). Reported once however many trees (traces) show it. `alone`: no parallel above
/// has another child, so a retry_on_fail under it restarts its skill with nothing run in between
/// (rules::skill_run_by). A child that is itself a processor is not followed: its later children may undo what
/// its first one posts.
void restarted_children(const std::string& owner, const description_view& parent, const tree_view& t, int node,
                        bool alone, Report& report, std::set<std::string>& said) {
  const node_record& n = t.nodes[node];
  if (n.kind == node_kind::sequence)
    for (int c = n.first_child; c >= 0 && t.nodes[c].next_sibling >= 0; c = t.nodes[c].next_sibling) {
      if (const int s = rules::skill_run_by(t, c, alone); s >= 0)
        contradicted_restart(owner, parent, t, c, s, alone, report, said);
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

void check_description_warnings(const SkillRegistry& skills, const LaunchTrees& trees, Report& report) {
  for (const std::string& name : skills.names()) {
    const RegisteredSkill* r = skills.find(name);
    duplicates_and_pre_post(*r->info, report);
    std::vector<traced_tree> runs;  // its tree, or each launch trace of a tree built at start
    if (const any_tree* tree = trees.tree_of(r->info); r->compound && tree != nullptr) runs.push_back({tree, ""});
    if (const StartCompound* start = trees.start_of(r->info))
      for (const StartTrace& t : start->traces)
        if (t.failure.empty()) runs.push_back({&t.tree, t.traced_with()});
    unestablished_posts(*r->info, runs, report);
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
