// The rules over a compound skill's tree, written once (docs/architecture.md#one-rule-set): the compiler runs them on
// `expand() const` at compile time, the launcher on task files and on `expand(const LaunchConfig&)` traces.
// Each finding goes to a Reporter, as for description_rules.hpp. Every skill node has its skill_info (a task's
// unknown skill becomes an empty no_fail node, reported by the task checks).
#pragma once

#include <ezskiros/dsl/description_rules.hpp>
#include <ezskiros/dsl/skill_info.hpp>
#include <ezskiros/dsl/tree.hpp>

namespace ezs::rules {

/// What a child's parameter is bound to in the parent: a parent parameter (index >= 0), a constant (specify of a
/// term or literal: -2), or nothing (-1).
inline constexpr int kConstant = -2;
inline constexpr int kUnbound = -1;

/// The binding of node `n` for its skill's parameter `child_param` (an index), or null.
constexpr const binding_record* binding_for(const tree_view& t, const node_record& n, int child_param) {
  for (int i = 0; i < n.binding_count; ++i) {
    const binding_record& b = t.bindings[n.first_binding + i];
    if (b.child_index == child_param) return &b;
  }
  return nullptr;
}

constexpr int parent_param_named(const description_view& parent, std::string_view name) {
  for (std::size_t i = 0; i < parent.param_count; ++i)
    if (same_text(parent.params[i].name, name)) return static_cast<int>(i);
  return kUnbound;
}

/// The parent parameter a child parameter stands for: its remap/specify, or the parent's parameter of the same
/// name (SkiROS2 matches names unless remapped).
constexpr int parent_of(const description_view& parent, const tree_view& t, const node_record& n, int child_param) {
  if (const binding_record* b = binding_for(t, n, child_param)) {
    if (b->kind == binding_kind::remap || b->kind == binding_kind::specify_param) return b->parent_param;
    return kConstant;
  }
  return parent_param_named(parent, n.skill->params[child_param].name);
}

constexpr bool is_sequence(node_kind k) {
  return k == node_kind::sequence || k == node_kind::sequence_star;
}

/// An array allocated for one evaluation of the rules and freed when it goes out of scope, also when a launch-time
/// reporter throws (constant evaluation must free what it allocates before it ends).
template <class T>
struct transient_array {
  T* items;
  constexpr explicit transient_array(std::size_t n) : items(new T[n]) {}
  transient_array(const transient_array&) = delete;
  transient_array& operator=(const transient_array&) = delete;
  constexpr ~transient_array() { delete[] items; }
};

/// Each node's parent (-1 for the root), computed once per tree: the rules walk up from a node to the sequences
/// around it. Sized to the tree: a tree has no bound on its nodes (a task file's, built at launch, but the file's
/// size), and a sequence whose parent were unknown would be taken for an outermost one.
class parent_nodes {
 public:
  constexpr explicit parent_nodes(const tree_view& t)
      : of_(t.node_count == 0 ? 1 : t.node_count), count_(t.node_count) {
    for (std::size_t i = 0; i < t.node_count; ++i) of_.items[i] = -1;
    for (std::size_t i = 0; i < t.node_count; ++i)
      for (int c = t.nodes[i].first_child; c >= 0; c = t.nodes[c].next_sibling) of_.items[c] = static_cast<int>(i);
  }
  [[nodiscard]] constexpr int operator[](int node) const {
    return node >= 0 && static_cast<std::size_t>(node) < count_ ? of_.items[node] : -1;
  }

 private:
  transient_array<int> of_;
  std::size_t count_;
};

/// Whether every child of a node of kind `k` has run when the node succeeds: a sequence's and a parallel_ff's
/// children all succeed, a retry_on_fail's child succeeded on its last start. A selector succeeds through one
/// child, known only when it runs (one before it may have failed part way); a parallel_fs stops the others at
/// the first success; a no_fail's child may have failed part way.
constexpr bool children_ran_if_succeeded(node_kind k) {
  return is_sequence(k) || k == node_kind::parallel_ff || k == node_kind::retry_on_fail;
}

/// Calls f(node index, ran) for every skill and unset node in the subtree rooted at `node`, in order; `ran` says
/// whether it has run when `node` succeeds (children_ran_if_succeeded on the whole path down).
template <class F>
constexpr void for_each_leaf_in(const tree_view& t, int node, F&& f, bool ran = true) {
  if (t.nodes[node].kind == node_kind::skill || t.nodes[node].kind == node_kind::unset) {
    f(node, ran);
    return;
  }
  const bool children_ran = ran && children_ran_if_succeeded(t.nodes[node].kind);
  for (int c = t.nodes[node].first_child; c >= 0; c = t.nodes[c].next_sibling) for_each_leaf_in(t, c, f, children_ran);
}

/// Whether the earlier siblings of `at` in its enclosing sequences, outermost first (the order they run in),
/// leave a value under `name`: a skill has it as an inferred parameter (it grounds it) or an optional one (an
/// output: SkiROS2's getOutputParams), not bound by the parent, and does not unspecify it (ezs::unspecify);
/// an ezs::unset of `name` after it forgets it. The rule reports only what is certain: a skill that may not have
/// run (for_each_leaf_in) still counts as providing, and an unset that may not have run forgets nothing.
constexpr void scan_earlier_siblings(const tree_view& t, const parent_nodes& parents, int at, std::string_view name,
                                     bool& provided) {
  const int up = parents[at];
  if (up < 0) return;
  scan_earlier_siblings(t, parents, up, name, provided);
  if (!is_sequence(t.nodes[up].kind)) return;
  for (int c = t.nodes[up].first_child; c >= 0 && c != at; c = t.nodes[c].next_sibling)
    for_each_leaf_in(t, c, [&](int s, bool ran) {
      const node_record& n = t.nodes[s];
      if (n.kind == node_kind::unset) {
        if (ran && same_text(t.bindings[n.first_binding].child_param, name)) provided = false;
        return;
      }
      const int i = n.skill->param_index(name);
      if (i >= 0 && (n.skill->params[i].options & option_unspecify) == 0 &&
          (n.skill->params[i].kind == param_kind::inferred || n.skill->params[i].kind == param_kind::optional) &&
          !binding_for(t, n, i))
        provided = true;
    });
}

/// Some earlier sibling (in an enclosing sequence) provides a parameter named `name`, so the value is shared
/// with the siblings that follow, as SkiROS2's blackboard shares it (scan_earlier_siblings says which).
constexpr bool provided_by_earlier_sibling(const tree_view& t, const parent_nodes& parents, int node,
                                           std::string_view name) {
  bool provided = false;
  scan_earlier_siblings(t, parents, node, name, provided);
  return provided;
}

/// The skill node before `node` (in the tree's order) with the parameter name closest to `key`, and that
/// parameter; {-1, -1} if no skill comes before it.
struct key_match {
  int node = -1;
  int param = -1;
  bool exact = false;
};
constexpr key_match key_before(const tree_view& t, int node, std::string_view key) {
  key_match best;
  std::size_t best_distance = ~std::size_t{0};
  for (int i = 0; i < node; ++i) {
    if (t.nodes[i].kind != node_kind::skill) continue;
    const skill_info& s = *t.nodes[i].skill;
    const int p = detail::closest_param(s, key);  // the exact name first
    if (p < 0) continue;
    if (same_text(s.params[p].name, key)) return {i, p, true};
    if (const std::size_t d = detail::edit_distance(key, s.params[p].name); d < best_distance) {
      best_distance = d;
      best = {i, p, false};
    }
  }
  return best;
}

/// An unset's key is what some earlier child has as a parameter: anything else is a name that was never set.
template <class Reporter>
constexpr void check_unset_key(const tree_view& t, int node, Reporter& report) {
  const key_match m = key_before(t, node, t.bindings[t.nodes[node].first_binding].child_param);
  if (!m.exact) report.unset_key(node, m.node, m.param);
}

/// A child's statement in the parent's terms: subject and object as parent parameters (or unbound).
constexpr condition_record in_parent_terms(const description_view& parent, const tree_view& t, const node_record& n,
                                           const condition_record& c) {
  condition_record out = c;
  out.subject = c.subject >= 0 ? parent_of(parent, t, n, c.subject) : c.subject;
  out.object = c.object >= 0 ? parent_of(parent, t, n, c.object) : c.object;
  return out;
}

/// Every skill node's parameters in the parent's terms (parent_of), computed once per tree: the sibling rule
/// asks for them pairwise, and parent_of compares names, which constant evaluation pays for each time. The
/// table is sized to the tree.
///
/// The sibling rule compares elements (element()). At compile time they are the parent's terms. At launch a
/// task's reporter may say which terms name one element (`int element_term(int node, int param, int term)`): two
/// task parameters with the same value, an element id written as an argument and a task parameter with it as
/// value, two spellings of one id (an id no task parameter has gets a term of its own past the parent's
/// parameters, which only the sibling rule compares). The other rules keep the terms as written: a binding names
/// the parameter it binds.
class parent_terms {
 public:
  template <class Reporter>
  constexpr parent_terms(const description_view& parent, const tree_view& t, Reporter& report)
      : first_(t.node_count + 1),
        terms_(offsets(t, first_.items) * (says_elements<Reporter> ? 2 : 1)),
        element_items_(terms_.items + (says_elements<Reporter> ? first_.items[t.node_count] : 0)) {
    for (std::size_t i = 0; i < t.node_count; ++i)
      for (int p = 0; p < first_.items[i + 1] - first_.items[i]; ++p) {
        terms_.items[first_.items[i] + p] = parent_of(parent, t, t.nodes[i], p);
        if constexpr (says_elements<Reporter>)
          element_items_[first_.items[i] + p] =
              report.element_term(static_cast<int>(i), p, terms_.items[first_.items[i] + p]);
      }
  }
  /// parent_of for parameter `param` of skill node `node`; a condition's absent subject or object (< 0) stays.
  [[nodiscard]] constexpr int operator()(int node, int param) const {
    return param >= 0 ? terms_.items[first_.items[node] + param] : param;
  }
  /// The same, as the element it names (the class comment).
  [[nodiscard]] constexpr int element(int node, int param) const {
    return param >= 0 ? element_items_[first_.items[node] + param] : param;
  }

 private:
  template <class Reporter>
  static constexpr bool says_elements = requires(Reporter& r) {
    r.element_term(0, 0, 0);
  };

  /// Fills `first` with where each node's parameters start in the table, and returns the table's size.
  static constexpr std::size_t offsets(const tree_view& t, int* first) {
    int total = 0;
    for (std::size_t i = 0; i < t.node_count; ++i) {
      first[i] = total;
      // By kind, not by a null test of `skill`: g++ under ASan cannot fold that (see same_entity).
      if (t.nodes[i].kind == node_kind::skill) total += static_cast<int>(t.nodes[i].skill->param_count);
    }
    first[t.node_count] = total;
    return total > 0 ? static_cast<std::size_t>(total) : 1;
  }

  transient_array<int> first_;  // declared before terms_: offsets() fills it
  transient_array<int> terms_;  // the terms, then (for a reporter that says which name one element) the elements
  int* element_items_;          // where the elements start in terms_: the terms themselves if the reporter does not say
};

template <class Reporter>
constexpr void check_child_bindings(const description_view& parent, const tree_view& t, const parent_nodes& parents,
                                    const parent_terms& terms, int node, Reporter& report) {
  const node_record& n = t.nodes[node];
  const skill_info& child = *n.skill;
  constexpr bool refused_where_written = requires {
    Reporter::bindings_refused_where_written;
  };
  // The child's parameters a remap or specify binds (the first 64): child<> checked their classes where it is
  // written (binding_fits), so the compile-time check tests only the parameters matched by name.
  std::uint64_t checked_where_written = 0;
  for (int i = 0; i < n.binding_count; ++i) {
    const binding_record& b = t.bindings[n.first_binding + i];
    const int target = b.child_index;
    if (target < 0) {
      report.unknown_child_param(node, i);
      continue;
    }
    // A tree built from child<> calls was refused these where they are written (bindings_apply_together); the
    // compile-time check says so, and does not look again.
    if constexpr (refused_where_written) {
      if (target < 64) checked_where_written |= std::uint64_t{1} << target;
      continue;
    }
    // The same child parameter bound twice.
    for (int j = 0; j < i; ++j)
      if (t.bindings[n.first_binding + j].child_index == target) report.bound_twice(node, target);
    if (b.kind != binding_kind::remap && b.kind != binding_kind::specify_param) continue;
    // Two of the child's parameters would bind this parent parameter: another binding to it, or the child's own
    // parameter of the parent parameter's name left to name matching (remaps of one child apply together): an
    // unbound parameter whose parent term (parent_terms, by name) is this one.
    for (std::size_t q = 0; q < child.param_count; ++q) {
      const int same_name = static_cast<int>(q);
      if (same_name != target && terms(node, same_name) == b.parent_param && !binding_for(t, n, same_name))
        report.remap_clash(node, same_name);
    }
    for (int j = 0; j < i; ++j) {
      const binding_record& other = t.bindings[n.first_binding + j];
      if ((other.kind == binding_kind::remap || other.kind == binding_kind::specify_param) &&
          other.parent_param == b.parent_param && other.child_index != target)
        report.remap_clash(node, target);
    }
  }
  for (std::size_t p = 0; p < child.param_count; ++p) {
    const param_record& cp = child.params[p];
    const int bound = terms(node, static_cast<int>(p));
    if (bound == kUnbound && cp.kind == param_kind::required && !cp.has_default &&
        !provided_by_earlier_sibling(t, parents, node, cp.name))
      report.unprovided(node, static_cast<int>(p));
    if (bound >= 0 && (p >= 64 || (checked_where_written & (std::uint64_t{1} << p)) == 0) &&
        cp.type == param_type::element && parent.params[bound].type == param_type::element &&
        !elements_can_be_both(parent.params[bound].cls, cp.cls))
      report.incompatible(node, static_cast<int>(p), bound);
  }
}

/// Whether a child parameter of node `a` and one of node `b` (both already mapped to the parent's terms by
/// in_parent_terms) stand for the same element. The same parent parameter is the same element; a constant
/// (specify) is the same as an equal constant; a parameter the parent does not bind at all is local to its
/// child, the same as another child's only when both have the same name (siblings share a value by name, as
/// provided_by_earlier_sibling says). Two unbound parameters of different names are different elements.
constexpr bool same_element(const tree_view& t, const node_record& a, int a_child_param, int a_parent,
                            const node_record& b, int b_child_param, int b_parent) {
  if (a_parent != b_parent) return false;
  if (a_parent >= 0 || a_child_param < 0 || b_child_param < 0) return true;
  if (a_parent == kUnbound) return same_text(a.skill->params[a_child_param].name, b.skill->params[b_child_param].name);
  const binding_record* ab = binding_for(t, a, a_child_param);
  const binding_record* bb = binding_for(t, b, b_child_param);
  if (ab == nullptr || bb == nullptr || ab->kind != bb->kind) return false;
  switch (ab->kind) {
    case binding_kind::specify_element:
      return ab->element == bb->element;
    case binding_kind::specify_term:
      // A term written in a task file or read from configuration has only its text.
      if (ab->term == nullptr || bb->term == nullptr) return ab->term == bb->term && ab->element == bb->element;
      return ab->term->iri == bb->term->iri;
    default:
      return false;  // literals: no element to compare
  }
}

/// Whether condition `a` of skill node `na` and condition `b` of skill node `nb` say the same thing, polarity aside,
/// about the same elements: their subjects and objects given in the parent's terms (parent_of, or
/// parent_terms::element), a constant compared by what it names (same_element).
constexpr bool same_statement_between(const tree_view& t, const node_record& na, const condition_record& a,
                                      int a_subject, int a_object, const node_record& nb, const condition_record& b,
                                      int b_subject, int b_object) {
  return same_statement_as(a, a_subject, a_object, b, b_subject, b_object) &&
         (a_subject != kConstant || same_element(t, na, a.subject, a_subject, nb, b.subject, b_subject)) &&
         (a.kind != condition_kind::relation || same_element(t, na, a.object, a_object, nb, b.object, b_object));
}

/// A parallel with more than one child: its children tick in turn, each between another's ticks.
constexpr bool ticks_children_together(const tree_view& t, const node_record& n) {
  return (n.kind == node_kind::parallel_ff || n.kind == node_kind::parallel_fs) && n.first_child >= 0 &&
         t.nodes[n.first_child].next_sibling >= 0;
}

/// Whether a retry_on_fail starts its child again with nothing else run in between: no parallel above it has
/// another child (`alone`), or it has no retries. Otherwise a sibling of that parallel may change the statement
/// before the next start, and a child that fails as it starts may succeed when started again.
constexpr bool restarts_alone(const node_record& retry, bool alone) {
  return alone || retry.retries == 0;
}

/// The skill a sequence's child runs, with its pre- and post-conditions: the child itself, or the skill under its
/// retry_on_fail when that restarts it alone (it needs the same pre-conditions every time, and succeeds only when
/// the skill does); -1 for anything else.
constexpr int skill_run_by(const tree_view& t, int node, bool alone) {
  while (t.nodes[node].kind == node_kind::retry_on_fail && t.nodes[node].first_child >= 0) {
    if (!restarts_alone(t.nodes[node], alone)) return -1;
    node = t.nodes[node].first_child;
  }
  return t.nodes[node].kind == node_kind::skill ? node : -1;
}

/// The skill node whose failure as it starts makes `node` fail as it starts, within the same tick, or -1. A skill
/// is its own. A sequence starts its first child and stops at its failure; a parallel starts its children in
/// order and ends at a failing first child (a parallel_ff at any failing child, a parallel_fs at the first to
/// finish); a retry_on_fail fails in the end when it restarts its child alone (restarts_alone). An unset succeeds
/// in the tick it starts: a sequence, a parallel_ff and a retry go on to the child after it in the same tick, and a
/// parallel_fs that starts with one succeeds. A selector tries its next child, a no_fail never fails: -1. Below a
/// parallel, the parallel's other children run between a retry's starts.
constexpr int skill_failing_at_start(const tree_view& t, int node, bool alone) {
  for (;;) {
    const node_record& n = t.nodes[node];
    if (n.kind == node_kind::skill) return node;
    if (n.first_child < 0) return -1;
    if (n.kind == node_kind::retry_on_fail) {
      if (!restarts_alone(n, alone)) return -1;
    } else if (n.kind == node_kind::parallel_ff || n.kind == node_kind::parallel_fs) {
      alone = alone && !ticks_children_together(t, n);
    } else if (!is_sequence(n.kind)) {
      return -1;
    }
    node = n.first_child;
    if (n.kind == node_kind::parallel_fs) continue;  // its first child: an unset there ends it (-1 below)
    while (node >= 0 && t.nodes[node].kind == node_kind::unset) node = t.nodes[node].next_sibling;
    if (node < 0) return -1;
  }
}

/// A post-condition of a sequence's child with its subject and object in the parent's terms (parent_terms), and
/// whether the child guarantees it or only may make it so.
struct posted {
  int node;
  int post;
  int subject;
  int object;
  bool guaranteed;
};

/// Whether condition kind `k` names a property (relation, abstract_relation, data, has_property).
constexpr bool about_a_property(condition_kind k) {
  return k == condition_kind::relation || k == condition_kind::abstract_relation || k == condition_kind::data ||
         k == condition_kind::has_property;
}

/// Whether conditions `a` and `b` are of one shape: one kind, about one property or class. same_statement_as
/// holds only for conditions of one shape.
constexpr bool same_shape(const condition_record& a, const condition_record& b) {
  if (a.kind != b.kind) return false;
  if (about_a_property(a.kind)) return same_entity(a.property, b.property);
  return a.kind != condition_kind::on_type || same_entity(a.type, b.type);
}

/// A hash of a condition's shape (same_shape), its subject and, for a relation, its object in the parent's terms:
/// FNV-1a over the property's or class's IRI. By kind, not by a null test of the pointers (see same_entity).
constexpr std::uint32_t statement_hash(const condition_record& c, int subject, int object) {
  std::uint32_t h = 2166136261u ^ static_cast<std::uint32_t>(c.kind);
  const auto mix = [&h](std::uint32_t v) { h = (h ^ v) * 16777619u; };
  if (about_a_property(c.kind) || c.kind == condition_kind::on_type)
    for (const char ch : c.kind == condition_kind::on_type ? c.type->iri : c.property->iri)
      mix(static_cast<unsigned char>(ch));
  mix(static_cast<std::uint32_t>(subject));
  if (c.kind == condition_kind::relation || c.kind == condition_kind::abstract_relation)
    mix(static_cast<std::uint32_t>(object));
  return h;
}

/// The post-conditions listed so far for one sequence's children (list_posts appends), in order. A pre-condition
/// reads the entries about its subject newest first (latest, previous) and stops at the first of its statement.
/// At launch each entry is also linked to the latest one before it about the same subject (and object, for a
/// relation) of the same shape, found by a hash of the two, so that a pre-condition reads only the entries it
/// could match: a task file's sequence may hold 100,000 skills, where reading every earlier entry for each
/// pre-condition was quadratic. A compound skill's tree, checked by the compiler, is small: there hashing the
/// IRIs costs more than the scan it saves (bench/compile/instruction_counts.sh), so the compiler scans.
class posted_list {
 public:
  constexpr posted_list(const tree_view& t, std::size_t capacity)
      : indexed_(!__builtin_is_constant_evaluated()),
        t_(t),
        items_(capacity),
        previous_(indexed_ ? capacity : 1),
        slots_(indexed_ ? slot_count(capacity) : 1),
        mask_(indexed_ ? slot_count(capacity) - 1 : 0) {
    for (std::size_t i = 0; indexed_ && i <= mask_; ++i) slots_.items[i] = -1;
  }
  constexpr void append(const posted& p) {
    if (indexed_) {
      const std::size_t slot = slot_of(post_of(p), p.subject, p.object);
      previous_.items[count_] = slots_.items[slot];
      slots_.items[slot] = static_cast<int>(count_);
    }
    items_.items[count_++] = p;
  }
  /// The latest entry about `subject` (and `object`) that may be of the statement of condition `c`, or -1.
  [[nodiscard]] constexpr int latest(const condition_record& c, int subject, int object) const {
    return indexed_ ? slots_.items[slot_of(c, subject, object)] : before(static_cast<int>(count_), subject);
  }
  /// The entry before entry `e` that may be of the same statement (about `subject`), or -1.
  [[nodiscard]] constexpr int previous(int e, int subject) const {
    return indexed_ ? previous_.items[e] : before(e, subject);
  }
  [[nodiscard]] constexpr const posted& operator[](std::size_t e) const { return items_.items[e]; }

 private:
  /// The latest entry before entry `e` about `subject`, or -1 (the compiler's scan).
  [[nodiscard]] constexpr int before(int e, int subject) const {
    while (--e >= 0 && items_.items[e].subject != subject) {
    }
    return e;
  }
  /// The slot of the key (open addressing, linear probing): the one holding its latest entry, else an empty one.
  [[nodiscard]] constexpr std::size_t slot_of(const condition_record& c, int subject, int object) const {
    const bool has_object = c.kind == condition_kind::relation || c.kind == condition_kind::abstract_relation;
    for (std::size_t i = statement_hash(c, subject, object) & mask_;; i = (i + 1) & mask_) {
      const int e = slots_.items[i];
      if (e < 0) return i;
      const posted& q = items_.items[e];
      if (q.subject == subject && (!has_object || q.object == object) && same_shape(post_of(q), c)) return i;
    }
  }
  [[nodiscard]] constexpr const condition_record& post_of(const posted& q) const {
    return t_.nodes[q.node].skill->sets[2][q.post];
  }
  /// Twice the entries at most, a power of two.
  static constexpr std::size_t slot_count(std::size_t capacity) {
    std::size_t n = 2;
    while (n < 2 * capacity) n *= 2;
    return n;
  }

  bool indexed_;  // at launch (the class comment)
  const tree_view& t_;
  transient_array<posted> items_;
  transient_array<int> previous_;
  transient_array<int> slots_;
  std::size_t mask_;
  std::size_t count_ = 0;
};

/// Lists the post-conditions of skill node `s` whose subject the parent gives (parent_terms): its top-level ones
/// as guaranteed when `guaranteed`, the alternatives of a disjunction (which guarantees none of them) and every
/// one of a skill that may not have run as statements it may change.
constexpr void list_posts(const tree_view& t, const parent_terms& terms, int s, bool guaranteed, posted_list& posts) {
  const skill_info& k = *t.nodes[s].skill;
  std::size_t alternatives_end = 0;  // past the alternatives of the latest disjunction
  for (std::size_t q = 0; q < k.set_sizes[2]; ++q) {
    const condition_record& post = k.sets[2][q];
    if (post.kind == condition_kind::any_of) {
      alternatives_end = q + 1 + post.alternatives;
      continue;
    }
    if (const int subject = terms.element(s, post.subject); subject != kUnbound)
      posts.append(
          {s, static_cast<int>(q), subject, terms.element(s, post.object), guaranteed && q >= alternatives_end});
  }
}

/// A pre-condition is contradicted when the latest earlier post-condition about the same statement, about the
/// same elements, guarantees it false: the child fails as it starts.
struct contradiction_found {
  int pre = -1;       // the pre-condition of the child, -1 if none (from `from` on) is contradicted
  std::size_t entry;  // the posts entry that contradicts it
};

/// The first top-level pre-condition of skill node `child`, from index `from` on, that the post-conditions listed
/// so far (posts) contradict.
constexpr contradiction_found next_contradicted_pre(const tree_view& t, const parent_terms& terms, int child,
                                                    const posted_list& posts, std::size_t from) {
  const node_record& n = t.nodes[child];
  for (std::size_t k = from; k < n.skill->set_sizes[0]; ++k) {
    const condition_record& pre = n.skill->sets[0][k];
    if (pre.kind == condition_kind::any_of) {
      k += pre.alternatives;  // a disjunction requires none alone
      continue;
    }
    const int subject = terms.element(child, pre.subject);
    if (subject == kUnbound) continue;
    const int object = terms.element(child, pre.object);
    for (int e = posts.latest(pre, subject, object); e >= 0; e = posts.previous(e, subject)) {
      const posted& p = posts[static_cast<std::size_t>(e)];
      const node_record& en = t.nodes[p.node];
      const condition_record& post = en.skill->sets[2][p.post];
      if (!same_statement_between(t, n, pre, subject, object, en, post, p.subject, p.object)) continue;
      if (p.guaranteed && polarity(post) != polarity(pre)) return {static_cast<int>(k), static_cast<std::size_t>(e)};
      break;
    }
  }
  return {-1, 0};
}

/// Reports each pre-condition of skill node `child` that the post-conditions listed so far contradict.
template <class Reporter>
constexpr void report_contradicted_pres(const tree_view& t, const parent_terms& terms, int child,
                                        const posted_list& posts, Reporter& report) {
  for (contradiction_found f = next_contradicted_pre(t, terms, child, posts, 0); f.pre >= 0;
       f = next_contradicted_pre(t, terms, child, posts, static_cast<std::size_t>(f.pre) + 1))
    report.sibling_contradiction(child, t.nodes[child].skill->sets[0][f.pre].subject, posts[f.entry].node, f.pre,
                                 posts[f.entry].post);
}

/// Lists the post-conditions of the skill nodes in [from, end) as statements they may change (list_posts).
constexpr void list_may_change(const tree_view& t, const parent_terms& terms, int from, int end, posted_list& posts) {
  for (int s = from; s < end; ++s)
    if (t.nodes[s].kind == node_kind::skill) list_posts(t, terms, s, false, posts);
}

/// A child of a sequence that is neither a skill nor a sequence (its subtree ends before node `end`), compared with
/// what the siblings before it posted; then what its skills post is listed as statements it may change. It
/// guarantees none of them: a no_fail's skill may fail and report success, a selector's or a parallel's children
/// may not all run. A child "fails as it starts" through skill_failing_at_start: a skill, the first skill of a
/// nested sequence or parallel, a retry_on_fail's that restarts alone (`alone`: no parallel above it has another
/// child).
/// - A selector fails when all of its children fail: when every child fails as it starts, the first child's
///   contradicted skill is reported. A child that fails as it starts changes nothing, so each is compared with
///   the same siblings.
/// - A parallel_ff fails with its first failing child. Its children start in order within one tick, and one that
///   started may have changed what it mentions already: each is compared with the siblings before the parallel
///   and with what the children before it may change.
/// - A parallel_fs ends with the status of whichever child finishes first, and it ticks its first child first:
///   only that child is compared. A retry_on_fail that restarts alone fails when its child fails as it starts.
///   A no_fail never fails, and is not compared.
template <class Reporter>
constexpr void compare_processor(const tree_view& t, const parent_terms& terms, int node, int end, bool alone,
                                 posted_list& posts, Reporter& report) {
  const node_kind kind = t.nodes[node].kind;
  if (kind == node_kind::parallel_ff) {
    const bool single = alone && !ticks_children_together(t, t.nodes[node]);
    for (int c = t.nodes[node].first_child; c >= 0; c = t.nodes[c].next_sibling) {
      if (const int child = skill_failing_at_start(t, c, single); child >= 0)
        report_contradicted_pres(t, terms, child, posts, report);
      list_may_change(t, terms, c, t.nodes[c].next_sibling >= 0 ? t.nodes[c].next_sibling : end, posts);
    }
    return;
  }
  if (kind == node_kind::selector || kind == node_kind::selector_star) {
    int first = -1;  // the first child's skill, while each child so far fails as it starts
    contradiction_found first_found{};
    for (int c = t.nodes[node].first_child; c >= 0; c = t.nodes[c].next_sibling) {
      const int child = skill_failing_at_start(t, c, alone);
      const contradiction_found f =
          child >= 0 ? next_contradicted_pre(t, terms, child, posts, 0) : contradiction_found{};
      if (f.pre < 0) {  // this child may succeed
        first = -1;
        break;
      }
      if (first < 0) {
        first = child;
        first_found = f;
      }
    }
    if (first >= 0)
      report.sibling_contradiction(first, t.nodes[first].skill->sets[0][first_found.pre].subject,
                                   posts[first_found.entry].node, first_found.pre, posts[first_found.entry].post);
  } else if (const int child = skill_failing_at_start(t, node, alone); child >= 0) {  // parallel_fs, retry_on_fail
    report_contradicted_pres(t, terms, child, posts, report);
  }
  list_may_change(t, terms, node + 1, end, posts);
}

/// Compares the children of sequence `seq` (its subtree ends before node `seq_end`) in order, with `posts` holding
/// what the siblings before them posted (check_sibling_contradictions). A nested sequence's children run in the
/// same order as the enclosing one's, each only after the one before succeeded: they are compared as if written
/// in its place. `alone`: no parallel above the sequence has another child (restarts_alone).
template <class Reporter>
constexpr void compare_children(const tree_view& t, const parent_terms& terms, int seq, int seq_end, bool alone,
                                posted_list& posts, Reporter& report) {
  for (int c = t.nodes[seq].first_child; c >= 0; c = t.nodes[c].next_sibling) {
    const int child = t.nodes[c].kind == node_kind::skill ? c : skill_run_by(t, c, alone);
    if (child < 0) {
      const int end = t.nodes[c].next_sibling >= 0 ? t.nodes[c].next_sibling : seq_end;
      if (is_sequence(t.nodes[c].kind))
        compare_children(t, terms, c, end, alone, posts, report);
      else
        compare_processor(t, terms, c, end, alone, posts, report);
      continue;
    }
    report_contradicted_pres(t, terms, child, posts, report);
    list_posts(t, terms, child, true, posts);
  }
}

/// In a sequence, a child's pre-condition that the latest earlier sibling mentioning the same statement, about
/// the same elements, guarantees false in its post-conditions: the sequence always fails there.
/// - A child is a skill, or one under a retry_on_fail that restarts it alone (skill_run_by). The children of a
///   nested sequence are compared as the enclosing sequence's (compare_children); tree() checks only the
///   outermost of nested sequences. Any other child (a selector, a parallel, a no_fail whose skill may fail and
///   report success) guarantees nothing, but what its skills' post-conditions mention it may change: a later
///   pre-condition on that is not compared with the siblings before it. A selector, a parallel or a retry_on_fail
///   that always fails as it starts is reported (compare_processor).
/// - Top-level pre-conditions only: a disjunction requires none of its alternatives alone. A disjunction among
///   the post-conditions guarantees none of its alternatives and may change each.
/// - Conditions are compared in the parent's terms. A subject is compared when the parent gives it: a parent
///   parameter, or a constant (a configured element, compared by same_element); a parameter the parent leaves
///   unbound is skipped. At launch a task file's arguments are compared by the element they name
///   (parent_terms::element).
/// One pass over the children in order lists each post-condition about such a subject once, with its terms; each
/// pre-condition reads the entries of its own statement's shape in that list from the latest (posted_list) and
/// stops at the latest match, instead of walking every earlier sibling's post-conditions.
template <class Reporter>
constexpr void check_sibling_contradictions(const tree_view& t, const parent_nodes& parents, const parent_terms& terms,
                                            int seq, Reporter& report) {
  // Pre-order layout: a child's subtree runs up to its next sibling, the last child's up to the sequence's end.
  int seq_end = static_cast<int>(t.node_count);
  for (int up = seq; up >= 0; up = parents[up])
    if (t.nodes[up].next_sibling >= 0) {
      seq_end = t.nodes[up].next_sibling;
      break;
    }
  std::size_t capacity = 0;
  for (int i = seq + 1; i < seq_end; ++i)
    if (t.nodes[i].kind == node_kind::skill) capacity += t.nodes[i].skill->set_sizes[2];
  if (capacity == 0) return;
  // Under a parallel with other children, those run between a retry_on_fail's starts (restarts_alone).
  bool alone = true;
  for (int up = parents[seq]; up >= 0; up = parents[up])
    if (ticks_children_together(t, t.nodes[up])) alone = false;
  posted_list posts(t, capacity);
  compare_children(t, terms, seq, seq_end, alone, posts, report);
}

/// What a tree's builders cannot refuse as they build it, since a constant evaluation that fails there would
/// fail inside the skill's record (skill_info_v): a retry count outside 0..max_retries, and a latch that does not
/// stand on a skill just after a skill in a sequence (latch_fits). The compile-time check reports them with the
/// other tree rules; build_launch_trees does for trees built at launch.
template <class Reporter>
constexpr void check_structure(const tree_view& t, Reporter& report) {
  for (std::size_t i = 0; i < t.node_count; ++i) {
    const node_record& n = t.nodes[i];
    if (n.kind == node_kind::retry_on_fail && (n.retries < 0 || n.retries > max_retries))
      report.retry_count(static_cast<int>(i));
    const node_record* previous = nullptr;
    for (int c = n.first_child; c >= 0; c = t.nodes[c].next_sibling) {
      if (!latch_fits(n.kind, previous, t.nodes[c])) report.latch(c);
      previous = &t.nodes[c];
    }
  }
}

/// The tree rules, in the order a reader fixes them: each child's bindings and each unset's key in the tree's
/// order, then the contradictions between siblings (a wrong binding can be what makes two siblings disagree).
template <class Reporter>
constexpr void tree(const description_view& parent, const tree_view& t, Reporter& report) {
  const parent_nodes parents(t);
  const parent_terms terms(parent, t, report);
  for (std::size_t i = 0; i < t.node_count; ++i) {
    const int n = static_cast<int>(i);
    if (t.nodes[i].kind == node_kind::skill) check_child_bindings(parent, t, parents, terms, n, report);
    if (t.nodes[i].kind == node_kind::unset) check_unset_key(t, n, report);
  }
  for (std::size_t i = 0; i < t.node_count; ++i) {
    const int n = static_cast<int>(i);
    if (is_sequence(t.nodes[i].kind) && (parents[n] < 0 || !is_sequence(t.nodes[parents[n]].kind)))
      check_sibling_contradictions(t, parents, terms, n, report);
  }
}

}  // namespace ezs::rules
