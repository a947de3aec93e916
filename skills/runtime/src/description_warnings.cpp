#include "ezskiros/runtime/description_warnings.hpp"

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
  }
}

}  // namespace ezs::runtime
