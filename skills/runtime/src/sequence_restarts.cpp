#include "ezskiros/runtime/sequence_restarts.hpp"

#include <cstdio>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include <ezskiros/dsl/condition_text.hpp>
#include <ezskiros/dsl/tree_rules.hpp>

#include "ezskiros/runtime/task.hpp"

namespace ezs::runtime {

namespace {

/// What an element compares by in same_element, as text: a parent parameter by its index; a constant by what it
/// names (an element id or a term as written, a term's IRI), a literal never equal to another; a parameter the
/// parent leaves unbound by its name (siblings share such a value by name).
std::string element_key(const tree_view& t, int node, int child_param, int term) {
  if (term >= 0 || child_param < 0) return std::to_string(term);
  const node_record& n = t.nodes[node];
  if (term == rules::kUnbound) return "u" + std::string(n.skill->params[child_param].name);
  const binding_record* b = rules::binding_for(t, n, child_param);
  if (b != nullptr && b->kind == binding_kind::specify_element) return "e" + std::string(b->element);
  if (b != nullptr && b->kind == binding_kind::specify_term)
    return b->term == nullptr ? "n" + std::string(b->element) : "t" + std::string(b->term->iri);
  return "l" + std::to_string(node) + ":" + std::to_string(child_param);
}

/// Which element of a condition a key leaves out (statement_key): none, or the one a restarted skill grounds anew
/// (regrounded), so that the key finds every post-condition about the same statement of any element there.
enum class wildcard { none, subject, object };

/// A condition of skill node `node` as a key, with polarity `positive`, its subject and object `x` in the parent's
/// terms (rules::in_parent_terms): two conditions rules::same_statement_between holds for have the same key (kind,
/// property or class, subject and object as they are compared, a datum's comparison and value), so that looking
/// up a key finds every candidate. `wild`: the element written as `*`. Empty where the parent leaves the subject
/// unbound and it is not the wildcard, and for a disjunction.
std::string statement_key(const tree_view& t, int node, const condition_record& c, const condition_record& x,
                          bool positive, wildcard wild = wildcard::none) {
  if (c.kind == condition_kind::any_of || (x.subject == rules::kUnbound && wild != wildcard::subject)) return {};
  std::string key = std::to_string(static_cast<int>(c.kind)) + (positive ? "+" : "-");
  if (c.kind == condition_kind::on_type) key += std::string(c.type->iri);
  if (rules::about_a_property(c.kind)) key += std::string(c.property->iri);
  key += "|" + (wild == wildcard::subject ? "*" : element_key(t, node, c.subject, x.subject));
  if (c.kind == condition_kind::relation)
    key += "|" + (wild == wildcard::object ? "*" : element_key(t, node, c.object, x.object));
  if (c.kind == condition_kind::abstract_relation) key += "|" + std::to_string(x.object);
  if (c.kind == condition_kind::data) {
    char number[40];
    // 0.0 and -0.0 are equal values (literal_value's ==), so they must make one key: + 0.0 turns -0.0 into 0.0.
    std::snprintf(number, sizeof number, "%a", c.value.number + 0.0);
    key += "|" + std::to_string(static_cast<int>(rules::normalize(c).op)) + ":" +
           std::to_string(static_cast<int>(c.value.kind)) + ":" + (c.value.boolean ? "1" : "0") + ":" + number + ":" +
           std::string(std::string_view(c.value.text));
  }
  return key;
}

/// The statement keys of a tree's post-conditions as small numbers, each built once per skill node: a sequence
/// nested in another's last child is compared with the same later skills as the one around it, and building the
/// keys again for each sequence above a skill made a task of sequences nested 63 deep (the task's limit) cost as
/// many times its skills (bench/limits/run.sh).
class StatementKeys {
 public:
  /// A top-level post-condition (not one an option added) of a skill node, with its keys: the statement
  /// (statement_key) and what it says of any subject, of any object (a relation's); -1 where a key is empty.
  struct Post {
    rules::posted entry;
    int statement;
    int any_subject;
    int any_object;
  };

  StatementKeys(const description_view& parent, const tree_view& t)
      : parent_(parent), t_(t), ranges_(t.node_count, {-1, 0}) {}

  /// The post-conditions of skill node `node`.
  const Post* posts_of(int node, std::size_t& count) {
    auto& [first, n] = ranges_[static_cast<std::size_t>(node)];
    if (first < 0) {
      first = static_cast<int>(posts_.size());
      const skill_info& k = *t_.nodes[node].skill;
      rules::for_each_top_level(k.sets[2], k.set_sizes[2], [&](std::size_t j) {
        const condition_record& post = k.sets[2][j];
        if (post.from_option) return;
        const condition_record x = rules::in_parent_terms(parent_, t_, t_.nodes[node], post);
        const bool positive = rules::polarity(post);
        const int any_object = post.kind == condition_kind::relation
                                   ? id_of(statement_key(t_, node, post, x, positive, wildcard::object))
                                   : -1;
        posts_.push_back({{node, static_cast<int>(j), x.subject, x.object, true},
                          id_of(statement_key(t_, node, post, x, positive)),
                          id_of(statement_key(t_, node, post, x, positive, wildcard::subject)),
                          any_object});
      });
      n = static_cast<int>(posts_.size()) - first;
    }
    count = static_cast<std::size_t>(n);
    return posts_.data() + first;
  }
  /// The number of `key`, or -1 where no post-condition has it.
  [[nodiscard]] int find(const std::string& key) const {
    const auto it = ids_.find(key);
    return it == ids_.end() ? -1 : it->second;
  }

 private:
  int id_of(std::string key) {
    if (key.empty()) return -1;
    return ids_.try_emplace(std::move(key), static_cast<int>(ids_.size())).first->second;
  }

  const description_view& parent_;
  const tree_view& t_;
  std::vector<std::pair<int, int>> ranges_;  // by node: the first of its posts_, and how many
  std::vector<Post> posts_;
  std::unordered_map<std::string, int> ids_;
};

/// The post-conditions of the skills that run after a child of one reactive sequence, by statement key, the
/// nearest last in each list. Filled from the sequence's last child to its first, so that each child is compared
/// with the children after it in one pass: time linear in the tree, however many children a task file gives.
class LaterPosts {
 public:
  explicit LaterPosts(StatementKeys& keys) : keys_(keys) {}

  /// The post-conditions of skill node `node`, which runs before those added so far.
  void add(int node) {
    std::size_t n = 0;
    const StatementKeys::Post* posts = keys_.posts_of(node, n);
    for (std::size_t i = 0; i < n; ++i) {
      const StatementKeys::Post& p = posts[i];
      if (p.statement >= 0) by_key_[p.statement].push_back(p.entry);
      for (const int any : {p.any_subject, p.any_object})
        if (any >= 0) any_element_.insert(any);
    }
  }
  /// Whether a post-condition added so far states what `key` (statement_key with a wildcard) says of some element.
  [[nodiscard]] bool states_of_some_element(const std::string& key) const {
    const int id = keys_.find(key);
    return id >= 0 && any_element_.count(id) != 0;
  }
  /// The nearest post-condition that guarantees pre-condition `pre` of skill node `s` false, or null. `x`: `pre` in
  /// the parent's terms (rules::in_parent_terms).
  [[nodiscard]] const rules::posted* contradicting(const tree_view& t, int s, const condition_record& pre,
                                                   const condition_record& x) const {
    const int id = keys_.find(statement_key(t, s, pre, x, !rules::polarity(pre)));
    const auto it = id < 0 ? by_key_.end() : by_key_.find(id);
    if (it == by_key_.end()) return nullptr;
    for (auto p = it->second.rbegin(); p != it->second.rend(); ++p) {
      const node_record& by = t.nodes[p->node];
      if (rules::same_statement_between(t, t.nodes[s], pre, x.subject, x.object, by, by.skill->sets[2][p->post],
                                        p->subject, p->object))
        return &*p;
    }
    return nullptr;
  }

 private:
  StatementKeys& keys_;
  std::unordered_map<int, std::vector<rules::posted>> by_key_;
  std::unordered_set<int> any_element_;
};

/// What a restarted child has posted itself when it finished: the top-level post-conditions of its skills in the
/// order they ran (rules::for_each_leaf_in), each with its subject and object in the parent's terms, guaranteed
/// where the skill has run when the child succeeds. A child skill's are its own.
std::vector<rules::posted> own_posts(const description_view& parent, const tree_view& t, int child) {
  std::vector<rules::posted> posts;
  rules::for_each_leaf_in(t, child, [&](int leaf, bool ran) {
    if (t.nodes[leaf].kind != node_kind::skill) return;
    const skill_info& k = *t.nodes[leaf].skill;
    rules::for_each_top_level(k.sets[2], k.set_sizes[2], [&](std::size_t j) {
      if (k.sets[2][j].from_option) return;
      const condition_record x = rules::in_parent_terms(parent, t, t.nodes[leaf], k.sets[2][j]);
      posts.push_back({leaf, static_cast<int>(j), x.subject, x.object, ran});
    });
  });
  return posts;
}

/// The post-condition the restarted child left standing that guarantees pre-condition `pre` of its skill node `s`
/// (`x` in the parent's terms) false, or null: of its own skills' posts about the statement, the last one decides,
/// as the sibling rule reads them.
const rules::posted* own_contradicting(const tree_view& t, int s, const condition_record& pre,
                                       const condition_record& x, const std::vector<rules::posted>& own) {
  for (auto p = own.rbegin(); p != own.rend(); ++p) {
    const node_record& by = t.nodes[p->node];
    const condition_record& post = by.skill->sets[2][p->post];
    if (!rules::same_statement_between(t, t.nodes[s], pre, x.subject, x.object, by, post, p->subject, p->object))
      continue;
    return p->guaranteed && rules::polarity(post) != rules::polarity(pre) ? &*p : nullptr;
  }
  return nullptr;
}

/// The element of a condition (`x`, in the parent's terms) that the parent leaves unbound, if any: the skill grounds it
/// again each time it starts (an inferred parameter is found in the world model anew), so a post-condition about
/// the element it had before contradicts the pre-condition only where nothing posted after it says the same of
/// another element, which the skill could find instead. In `sequence(sequence_star(pick, place), wait)` the pick
/// started again finds the object where place put it (a location that contains it), and picks it again.
wildcard regrounded(const condition_record& x) {
  if (x.subject == rules::kUnbound) return wildcard::subject;
  return x.kind == condition_kind::relation && x.object == rules::kUnbound ? wildcard::object : wildcard::none;
}

/// Whether one of the restarted child's own posts after `after` (one that may have run is enough) states what
/// `key`, a statement_key with wildcard `wild`, says of some element.
bool states_of_some_element(const tree_view& t, const std::vector<rules::posted>& own, const rules::posted* after,
                            const std::string& key, wildcard wild) {
  for (const rules::posted* p = after + 1; p != own.data() + own.size(); ++p) {
    const condition_record& post = t.nodes[p->node].skill->sets[2][p->post];
    condition_record x = post;
    x.subject = p->subject;
    x.object = p->object;
    if (statement_key(t, p->node, post, x, rules::polarity(post), wild) == key) return true;
  }
  return false;
}

/// A warning about one child of a reactive sequence, before it is reported (in the tree's order, once).
struct finding {
  source_line at;
  bool rerun;  // sequence-rerun, else sequence-restart
  std::string message;
};

/// Whether child `child` of a sequence runs skill node `s` itself: it is `s`, or a retry that restarts `s` alone;
/// else `s` is the first skill of a nested processor.
bool runs_itself(const tree_view& t, int child, int s) {
  return rules::skill_run_by(t, child, true) == s;
}

/// How a message names skill node `s`, started again as child `child` of a sequence begins (`itself`: runs_itself).
std::string started_again(const tree_view& t, int child, int s, bool itself) {
  const std::string name = "'" + std::string(t.nodes[s].skill->name);
  if (itself) return name + "' is started again on every tick a later child of its sequence still runs";
  return name + "', with which a " + processor_name(t.nodes[child].kind) +
         " child of a sequence begins, is started again with it on every tick a later child of the sequence still "
         "runs";
}

/// Each top-level pre-condition of skill node `s`, which starts child `child` of a reactive sequence (the child
/// itself, the skill a retry restarts alone, or the first skill of a nested processor: rules::skill_failing_at_start),
/// that the child left false (own_contradicting) or a skill after it guarantees false (`later`): started again,
/// `s` fails (sequence-restart, reported at its line with the first such post-condition, the child's own first:
/// appended to `found_out`).
bool contradicted_restart(const std::string& owner, const description_view& parent, const tree_view& t, int child,
                          int s, bool itself, const LaterPosts& later, std::vector<finding>& found_out) {
  const node_record& ns = t.nodes[s];
  const skill_info& k = *ns.skill;
  const std::vector<rules::posted> own = own_posts(parent, t, child);
  const char* kind = processor_name(t.nodes[child].kind);
  const std::string started = started_again(t, child, s, itself);
  bool contradicted = false;
  rules::for_each_top_level(k.sets[0], k.set_sizes[0], [&](std::size_t i) {
    const condition_record& pre = k.sets[0][i];
    if (pre.from_option) return;
    const condition_record x = rules::in_parent_terms(parent, t, ns, pre);
    const rules::posted* p = own_contradicting(t, s, pre, x, own);
    const bool by_child = p != nullptr;
    if (!by_child) p = later.contradicting(t, s, pre, x);
    if (p == nullptr) return;
    if (const wildcard wild = regrounded(x); wild != wildcard::none) {
      const std::string found_anew = statement_key(t, s, pre, x, rules::polarity(pre), wild);
      if (later.states_of_some_element(found_anew) || (by_child && states_of_some_element(t, own, p, found_anew, wild)))
        return;
    }
    const node_record& nb = t.nodes[p->node];
    const std::string by_whom = p->node == s ? " where its post-condition is "
                                : by_child   ? " where '" + std::string(nb.skill->name) + "' (line " +
                                                 std::to_string(nb.at.line) + "), after it in the " + kind + ", posts "
                                           : " where the later skill '" + std::string(nb.skill->name) + "' (line " +
                                                 std::to_string(nb.at.line) + ") posts ";
    std::string message = owner + ": " + started + " (a sequence is reactive), and needs " +
                          condition_text(pre, k.params, k.param_count) + by_whom +
                          condition_text(nb.skill->sets[2][p->post], nb.skill->params, nb.skill->param_count) +
                          ": started again, it fails. For one action after another, use sequence_star";
    found_out.push_back({ns.at, false, std::move(message)});
    contradicted = true;
  });
  return contradicted;
}

/// A child of a reactive sequence that acts (a skill of it that has run when it succeeds has a post-condition),
/// started again where nothing posted makes the skill it begins with (`s`) fail (contradicted_restart found
/// none): it does its work again, on every tick a later child still runs (sequence-rerun, reported at `s`'s line
/// with the first acting skill's first post-condition: appended to `found_out`). In `sequence(sequence_star(pick,
/// place), home)` the robot picks and places the object again while home is preempted, tick after tick.
void reran(const std::string& owner, const tree_view& t, int child, int s, bool itself,
           std::vector<finding>& found_out) {
  int acting = -1;
  int post = -1;
  rules::for_each_leaf_in(t, child, [&](int leaf, bool ran) {
    if (acting >= 0 || !ran || t.nodes[leaf].kind != node_kind::skill) return;
    const skill_info& k = *t.nodes[leaf].skill;
    rules::for_each_top_level(k.sets[2], k.set_sizes[2], [&](std::size_t j) {
      if (post < 0 && !k.sets[2][j].from_option) post = static_cast<int>(j);
    });
    if (post >= 0) acting = leaf;
  });
  if (acting < 0) return;
  const node_record& na = t.nodes[acting];
  const std::string doer =
      itself ? std::string("it posts ")
             : "'" + std::string(na.skill->name) + "' (line " + std::to_string(na.at.line) + ") posts ";
  found_out.push_back(
      {t.nodes[s].at, true,
       owner + ": " + started_again(t, child, s, itself) +
           " (a sequence is reactive), and nothing posted makes it fail: " + (itself ? "it" : "the child") +
           " does its work again each time (" + doer +
           condition_text(na.skill->sets[2][post], na.skill->params, na.skill->param_count) +
           "); where that takes more than a tick, the later child is preempted. For one action after another, use "
           "sequence_star"});
}

/// The children of reactive sequence `seq`, from the last to the first: each child skill (or one under a
/// retry_on_fail that restarts it alone, `alone`) compared with what it and the skills after it post by a tick it
/// is started again. Those are, of each later child, its skills that have run when it succeeds
/// (rules::for_each_leaf_in); of the last child, whose success ends the sequence, only those that finish while
/// another of its skills still runs: all but its last when it is a sequence or a sequence_star, else none (a
/// parallel's children may finish in any order).
void restarted_in(const std::string& owner, const description_view& parent, const tree_view& t, int seq, bool alone,
                  StatementKeys& keys, Report& report, std::set<std::string>& said) {
  std::vector<int> children;
  for (int c = t.nodes[seq].first_child; c >= 0; c = t.nodes[c].next_sibling) children.push_back(c);
  if (children.size() < 2) return;
  LaterPosts later(keys);
  std::vector<std::vector<finding>> found(children.size());  // by child
  for (std::size_t i = children.size(); i-- > 0;) {
    const int c = children[i];
    if (i + 1 < children.size())
      if (const int s = rules::skill_failing_at_start(t, c, alone); s >= 0) {
        const bool itself = runs_itself(t, c, s);
        if (!contradicted_restart(owner, parent, t, c, s, itself, later, found[i]))
          reran(owner, t, c, s, itself, found[i]);
      }
    const bool last = i + 1 == children.size();
    if (last && !rules::is_sequence(t.nodes[c].kind)) continue;
    std::vector<int> skills;  // that have run when it succeeds, in order
    rules::for_each_leaf_in(t, c, [&](int leaf, bool ran) {
      if (ran && t.nodes[leaf].kind == node_kind::skill) skills.push_back(leaf);
    });
    if (last && !skills.empty()) skills.pop_back();
    for (std::size_t k = skills.size(); k-- > 0;) later.add(skills[k]);
  }
  // In the tree's order, once however many trees (traces) show a finding.
  for (auto& of_child : found)
    for (finding& f : of_child)
      if (said.insert(std::string(f.at.file) + ":" + std::to_string(f.at.line) + f.message).second) {
        // Each code written out where it is reported: tests/docs/CheckDiagnosticCodes.cmake finds it there.
        const std::string file(f.at.file);
        if (f.rerun)
          report.warning("sequence-rerun", file, static_cast<int>(f.at.line), std::move(f.message));
        else
          report.warning("sequence-restart", file, static_cast<int>(f.at.line), std::move(f.message));
      }
}

/// A reactive sequence starts its finished children again on every tick a later child still runs
/// (docs/processors.md#sequence). A child fails when started again where the skill it starts with needs the
/// opposite of what the child left standing, or of what a skill after it has posted by then (contradicted_restart);
/// else, where it acts, it does its work again (reran). Reported once however many trees (traces) show it. `alone`: no
/// parallel above has another child, so a retry_on_fail under it restarts its child with nothing run in between
/// (rules::skill_failing_at_start).
void restarted_children(const std::string& owner, const description_view& parent, const tree_view& t, int node,
                        bool alone, StatementKeys& keys, Report& report, std::set<std::string>& said) {
  const node_record& n = t.nodes[node];
  if (n.kind == node_kind::sequence) restarted_in(owner, parent, t, node, alone, keys, report, said);
  for (int c = n.first_child; c >= 0; c = t.nodes[c].next_sibling)
    restarted_children(owner, parent, t, c, alone && !rules::ticks_children_together(t, n), keys, report, said);
}

void restarted_children(const std::string& owner, const description_view& parent, const any_tree& tree, Report& report,
                        std::set<std::string>& said) {
  const tree_view t = tree.view();
  if (t.node_count == 0) return;
  StatementKeys keys(parent, t);
  restarted_children(owner, parent, t, 0, true, keys, report, said);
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
