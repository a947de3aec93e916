// Compound skills: `constexpr auto expand() const` returns a behaviour tree of processors and children,
// built by the functions below. The tree is a constant (checked at compile time by tree_rules.hpp), a
// run-time structure for the executor, and trace records for the launch checker: the same records.
#pragma once

#include <cstddef>
#include <string_view>

#include <ezskiros/dsl/child_checks.hpp>
#include <ezskiros/dsl/fixed_string.hpp>
#include <ezskiros/dsl/skill_info.hpp>

namespace ezs {

/// SkiROS2's processors, and a skill node.
enum class node_kind : std::uint8_t {
  sequence,       // Serial: children in order, stops at the first failure
  sequence_star,  // SerialStar: as sequence, resuming at the running child
  selector,       // Selector: the first child that succeeds
  selector_star,  // SelectorStar
  parallel_ff,    // ParallelFf: all at once, fails at the first failure
  parallel_fs,    // ParallelFs: all at once, succeeds at the first success
  retry_on_fail,  // RetryOnFail(n): its child, retried up to n times
  no_fail,        // NoFail: its child, failure reported as success
  skill,          // a child skill
  unset           // BbUnsetParam: forgets what earlier children produced under a key (its one binding names it)
};

enum class binding_kind : std::uint8_t {
  remap,            // the child's parameter is a parent parameter
  specify_param,    // the same, written as specify
  specify_term,     // fixed to a class or property
  specify_literal,  // fixed to a literal
  specify_element   // fixed to a world-model element (task files: Object="skiros:Product-3")
};

/// One remap or specify of a child: `remap<"PlacingLocation">(Target)`, `specify<"Relation">(skiros::at{})`.
struct binding_record {
  std::string_view child_param;
  /// The index of `child_param` among the child's parameters (-1: none of them), set where the binding is built
  /// (child<>, a task file), so that the tree rules compare indices, not names: constant evaluation pays for
  /// every character compared (bench/compile/instruction_counts.sh).
  int child_index = -1;
  binding_kind kind = binding_kind::remap;
  int parent_param = -1;                       // remap, specify_param: the parent's parameter index
  const entity_names* term = nullptr;          // specify_term: the class or property
  param_type term_type = param_type::element;  // specify_term: class_term or property_term
  literal_value value{};                       // specify_literal
  std::string_view element;                    // specify_element: the element id as written
  std::string_view config_key;                 // a configured value's key (LaunchConfig::get<C>), else empty
  source_line at = no_source_line;
};

struct node_record {
  node_kind kind = node_kind::skill;
  bool latched = false;               // ezs::latch: the previous sibling's post-conditions are pre-conditions too
  int retries = 0;                    // retry_on_fail
  const skill_info* skill = nullptr;  // skill
  int first_binding = 0;
  int binding_count = 0;
  int first_child = -1;  // pre-order layout: the first child follows its parent
  int next_sibling = -1;
  source_line at = no_source_line;
};

/// A tree of N nodes and B bindings, root at 0.
template <std::size_t N, std::size_t B>
struct tree {
  static constexpr std::size_t node_count = N;
  static constexpr std::size_t binding_count = B;
  node_record nodes[N]{};
  binding_record bindings[B == 0 ? 1 : B]{};
};

template <class T>
inline constexpr bool is_tree_v = false;
template <std::size_t N, std::size_t B>
inline constexpr bool is_tree_v<tree<N, B>> = true;
template <class T>
concept tree_node = is_tree_v<T>;

/// A read-only view of any tree's records: what the rules and the executor walk.
struct tree_view {
  const node_record* nodes = nullptr;
  std::size_t node_count = 0;
  const binding_record* bindings = nullptr;
  std::size_t binding_count = 0;
};
template <std::size_t N, std::size_t B>
constexpr tree_view view_of(const tree<N, B>& t) {
  return {t.nodes, N, t.bindings, B};
}

// ---- bindings ------------------------------------------------------------------------------------------
template <fixed_string Name, class ParentParam>
struct remap_arg {
  static constexpr fixed_string name = Name;
  static constexpr std::string_view child_param = Name.view();
  using value_type = ParentParam;
  binding_record record;
};
template <fixed_string Name, class Value>
struct specify_arg {
  static constexpr fixed_string name = Name;
  static constexpr std::string_view child_param = Name.view();
  using value_type = Value;
  binding_record record;
};

namespace detail {
/// A binding of the child's parameter `child_param`, written at `at`, before its kind and value.
constexpr binding_record binding_of(std::string_view child_param, source_line at) {
  binding_record r{};
  r.child_param = child_param;
  r.at = at;
  return r;
}
/// A remap's binding, by one non-template function: remap<> is instantiated for every name and parameter type, and
/// filling the record field by field there was instantiated again each time (as records.hpp's make_condition).
constexpr binding_record remap_record(std::string_view child_param, int parent_param, source_line at) {
  binding_record r = binding_of(child_param, at);
  r.kind = binding_kind::remap;
  r.parent_param = parent_param;
  return r;
}
/// A leaf's record (a child skill, an unset), as remap_record.
constexpr node_record leaf_node(node_kind kind, const skill_info* skill, int binding_count, source_line at) {
  node_record r{};
  r.kind = kind;
  r.skill = skill;
  r.binding_count = binding_count;
  r.at = at;
  return r;
}
}  // namespace detail

/// The child's parameter `Name` is the parent's parameter `p` (SkiROS2 remap).
template <fixed_string Name, class P>
requires requires {
  typename P::ezs_tag;
}
constexpr remap_arg<Name, P> remap(const P& p, const char* file = __builtin_FILE(), unsigned line = __builtin_LINE()) {
  return {detail::remap_record(Name.view(), p.ezs_index, {file, line})};
}

/// The class `C` as a value, for specify of an ezs::class_term parameter:
/// `specify<"Type">(ezs::type<skiros::Product>)`.
template <class C>
struct class_value {
  using ezs_term = C;
};
template <class C>
inline constexpr class_value<C> type{};

/// The child's parameter `Name` is fixed to `v`: a parent parameter, a class (ezs::type<C>), a property
/// (`skiros::at{}`), a literal of the child parameter's datatype, or a configured value (LaunchConfig::get<C>).
template <fixed_string Name, class V>
constexpr specify_arg<Name, detail::specify_value_t<V>> specify(const V& v, const char* file = __builtin_FILE(),
                                                                unsigned line = __builtin_LINE()) {
  binding_record r = detail::binding_of(Name.view(), {file, line});
  using T = detail::specify_value_t<V>;
  if constexpr (requires { typename T::ezs_configured; }) {  // LaunchConfig::get<C>: checked at launch
    constexpr param_type type = param_type_of<typename T::ezs_configured>();
    r.kind = type == param_type::element   ? binding_kind::specify_element
             : type == param_type::literal ? binding_kind::specify_literal
                                           : binding_kind::specify_term;
    if (type != param_type::element && type != param_type::literal) r.term_type = type;
    r.element = v.text;
    r.config_key = v.key;
  } else if constexpr (requires { typename T::ezs_tag; }) {
    r.kind = binding_kind::specify_param;
    r.parent_param = v.ezs_index;
  } else if constexpr (requires { typename T::ezs_term; }) {
    r.kind = binding_kind::specify_term;
    r.term = &names_of<typename T::ezs_term>;
    r.term_type = param_type::class_term;
  } else if constexpr (ObjectProperty<T> || DataProperty<T>) {
    r.kind = binding_kind::specify_term;
    r.term = &names_of<T>;
    r.term_type = param_type::property_term;
  } else {
    r.kind = binding_kind::specify_literal;
    r.value = to_literal(v);
  }
  return {r};
}

// ---- nodes ---------------------------------------------------------------------------------------------
namespace detail {
template <class Child, class... Args>
constexpr tree<1, sizeof...(Args)> make_child(source_line at, const Args&... args) {
  tree<1, sizeof...(Args)> t{
      {leaf_node(node_kind::skill, &skill_info_v<Child>, static_cast<int>(sizeof...(Args)), at)}};
  std::size_t i = 0;
  ((t.bindings[i] = args.record, t.bindings[i++].child_index = child_param_index_v<Child, Args::name>), ...);
  return t;
}
}  // namespace detail

/// A child skill with its remaps and specifies. Each argument is checked against the child's parameters
/// where it is written (child_checks.hpp): an unknown name, an incompatible class, a wrong value, a parameter
/// bound twice, two child parameters bound to one parent parameter. One
/// overload per arity rather than a pack: a constraint on a pack is a fold, which g++ does not explain. The
/// defaulted file and line are the call's: the tree rules' diagnostics name that line.
template <skill_description Child>
constexpr tree<1, 0> child(const char* file = __builtin_FILE(), unsigned line = __builtin_LINE()) {
  return detail::make_child<Child>({file, line});
}
template <skill_description Child, class A1>
requires child_argument_of<A1, Child> && term_relations_fit<Child, A1> && bindings_apply_together<Child, A1>
constexpr tree<1, 1> child(const A1& a1, const char* file = __builtin_FILE(), unsigned line = __builtin_LINE()) {
  return detail::make_child<Child>({file, line}, a1);
}
template <skill_description Child, class A1, class A2>
requires child_argument_of<A1, Child> && child_argument_of<A2, Child> && term_relations_fit<Child, A1, A2> &&
    bindings_apply_together<Child, A1, A2>
constexpr tree<1, 2> child(const A1& a1, const A2& a2, const char* file = __builtin_FILE(),
                           unsigned line = __builtin_LINE()) {
  return detail::make_child<Child>({file, line}, a1, a2);
}
template <skill_description Child, class A1, class A2, class A3>
requires child_argument_of<A1, Child> && child_argument_of<A2, Child> && child_argument_of<A3, Child> &&
    term_relations_fit<Child, A1, A2, A3> && bindings_apply_together<Child, A1, A2, A3>
constexpr tree<1, 3> child(const A1& a1, const A2& a2, const A3& a3, const char* file = __builtin_FILE(),
                           unsigned line = __builtin_LINE()) {
  return detail::make_child<Child>({file, line}, a1, a2, a3);
}
template <skill_description Child, class A1, class A2, class A3, class A4>
requires child_argument_of<A1, Child> && child_argument_of<A2, Child> && child_argument_of<A3, Child> &&
    child_argument_of<A4, Child> && term_relations_fit<Child, A1, A2, A3, A4> &&
    bindings_apply_together<Child, A1, A2, A3, A4>
constexpr tree<1, 4> child(const A1& a1, const A2& a2, const A3& a3, const A4& a4, const char* file = __builtin_FILE(),
                           unsigned line = __builtin_LINE()) {
  return detail::make_child<Child>({file, line}, a1, a2, a3, a4);
}
template <skill_description Child, class A1, class A2, class A3, class A4, class A5>
requires child_argument_of<A1, Child> && child_argument_of<A2, Child> && child_argument_of<A3, Child> &&
    child_argument_of<A4, Child> && child_argument_of<A5, Child> && term_relations_fit<Child, A1, A2, A3, A4, A5> &&
    bindings_apply_together<Child, A1, A2, A3, A4, A5>
constexpr tree<1, 5> child(const A1& a1, const A2& a2, const A3& a3, const A4& a4, const A5& a5,
                           const char* file = __builtin_FILE(), unsigned line = __builtin_LINE()) {
  return detail::make_child<Child>({file, line}, a1, a2, a3, a4, a5);
}
template <skill_description Child, class A1, class A2, class A3, class A4, class A5, class A6>
requires child_argument_of<A1, Child> && child_argument_of<A2, Child> && child_argument_of<A3, Child> &&
    child_argument_of<A4, Child> && child_argument_of<A5, Child> && child_argument_of<A6, Child> &&
    term_relations_fit<Child, A1, A2, A3, A4, A5, A6> && bindings_apply_together<Child, A1, A2, A3, A4, A5, A6>
constexpr tree<1, 6> child(const A1& a1, const A2& a2, const A3& a3, const A4& a4, const A5& a5, const A6& a6,
                           const char* file = __builtin_FILE(), unsigned line = __builtin_LINE()) {
  return detail::make_child<Child>({file, line}, a1, a2, a3, a4, a5, a6);
}

namespace detail {
/// What an unset node points at as its skill: the name "unset", no parameters, and its key kept in the first
/// parameter record (beyond param_count, so no rule sees it) for the unset-key diagnostic to name.
template <fixed_string Key>
struct unset_key_record {
  static constexpr param_record make() {
    param_record r = blank_param();
    r.name = Key.view();
    return r;
  }
  static constexpr param_record params[1] = {make()};
};
template <fixed_string Key>
consteval skill_info make_unset_info() {
  skill_info info;
  info.name = "unset";
  info.params = unset_key_record<Key>::params;
  return info;
}
template <fixed_string Key>
inline constexpr skill_info unset_info_v = make_unset_info<Key>();
}  // namespace detail

/// SkiROS2's `BbUnsetParam` with `remap={"Parameter": "StartLocation"}`: forgets what earlier children of this
/// compound produced under `Key`, so the children after it do not take it (docs/processors.md#unset). `Key`
/// must be a parameter name of an earlier child in the tree (rules::check_unset_key, unset-key).
template <fixed_string Key>
constexpr tree<1, 1> unset(const char* file = __builtin_FILE(), unsigned line = __builtin_LINE()) {
  return {{detail::leaf_node(node_kind::unset, &detail::unset_info_v<Key>, 1, {file, line})},
          {detail::binding_of(Key.view(), {file, line})}};
}

/// SkiROS2's `addChild(child, latch=True)`: the previous sibling's post-conditions become pre-conditions of this
/// child, so it starts only if what the previous sibling established still holds. They are read with this
/// child's parameters where it has one of the same name, else with the previous sibling's. Only for a skill
/// that follows a skill in a sequence (rules::check_structure; docs/processors.md#latch).
template <std::size_t B>
constexpr tree<1, B> latch(tree<1, B> child, const char* file = __builtin_FILE(), unsigned line = __builtin_LINE()) {
  child.nodes[0].latched = true;
  if (child.nodes[0].at.line == 0) child.nodes[0].at = {file, line};  // a child without bindings has none
  return child;
}

/// Where a latch may stand: on a skill node, in a sequence, after a skill node (SkiROS2 latches to the child
/// before; in a selector that one failed, in a parallel it has just started).
constexpr bool latch_fits(node_kind processor, const node_record* previous, const node_record& child) {
  return !child.latched ||
         (child.kind == node_kind::skill && previous != nullptr && previous->kind == node_kind::skill &&
          (processor == node_kind::sequence || processor == node_kind::sequence_star));
}

namespace detail {
template <std::size_t N, std::size_t B, std::size_t CN, std::size_t CB>
constexpr void append(tree<N, B>& out, std::size_t& n, std::size_t& b, int& previous, const tree<CN, CB>& c) {
  const int offset = static_cast<int>(n);
  for (std::size_t i = 0; i < CN; ++i) {
    node_record r = c.nodes[i];
    r.first_binding += static_cast<int>(b);
    if (r.first_child >= 0) r.first_child += offset;
    if (r.next_sibling >= 0) r.next_sibling += offset;
    out.nodes[n + i] = r;
  }
  for (std::size_t i = 0; i < CB; ++i) out.bindings[b + i] = c.bindings[i];
  if (previous >= 0) out.nodes[static_cast<std::size_t>(previous)].next_sibling = offset;
  previous = offset;
  n += CN;
  b += CB;
}

template <node_kind Kind, tree_node... Children>
constexpr auto processor(int retries, source_line at, const Children&... children) {
  constexpr std::size_t N = 1 + (Children::node_count + ... + 0);
  constexpr std::size_t B = (Children::binding_count + ... + 0);
  tree<N, B> out{};
  out.nodes[0].kind = Kind;
  out.nodes[0].retries = retries;
  out.nodes[0].at = at;
  out.nodes[0].first_child = sizeof...(Children) > 0 ? 1 : -1;
  std::size_t n = 1, b = 0;
  int previous = -1;
  (append(out, n, b, previous, children), ...);
  return out;
}
}  // namespace detail

#define EZS_PROCESSOR_(fn, kind)                                               \
  template <tree_node... Children>                                             \
  constexpr auto fn(const Children&... children) {                             \
    return detail::processor<node_kind::kind>(0, no_source_line, children...); \
  }
EZS_PROCESSOR_(sequence, sequence)
EZS_PROCESSOR_(sequence_star, sequence_star)
EZS_PROCESSOR_(selector, selector)
EZS_PROCESSOR_(selector_star, selector_star)
EZS_PROCESSOR_(parallel_ff, parallel_ff)
EZS_PROCESSOR_(parallel_fs, parallel_fs)
#undef EZS_PROCESSOR_

/// The most retries `retry_on_fail` takes, in `expand()` and in task files (docs/processors.md).
inline constexpr int max_retries = 1000;

/// Its child, retried up to `n` times after a failure (0 <= n <= max_retries).
template <tree_node Child>
constexpr auto retry_on_fail(int n, const Child& c, const char* file = __builtin_FILE(),
                             unsigned line = __builtin_LINE()) {
  // Out of range: reported with the tree rules (rules::check_structure), naming this line.
  return detail::processor<node_kind::retry_on_fail>(n, {file, line}, c);
}
/// Its child; a failure is reported as success.
template <tree_node Child>
constexpr auto no_fail(const Child& c) {
  return detail::processor<node_kind::no_fail>(0, no_source_line, c);
}

// ---- trees that depend on launch configuration -----------------------------------------------------------
// Declared here, defined in launch_tree.hpp (std::string and std::vector stay out of the DSL's include cost).
class LaunchConfig;
class StartValues;
struct any_tree;

/// A compound skill whose tree is known at compile time.
template <class S>
concept static_compound = requires(const S& s) {
  { s.expand() } -> tree_node;
};
#ifndef EZS_NO_CHECKS
/// A static compound skill's record carries what the tree rules found in its tree (skill_info.hpp).
template <class S>
requires static_compound<S>
inline constexpr skill_info skill_info_v<S> = detail::make_compound_info<S>();
#endif
/// A compound skill whose tree depends on launch configuration.
template <class S>
concept configured_compound = requires(const S& s, const LaunchConfig& c) {
  s.expand(c);
};
/// A compound skill whose tree is built when it starts, from its parameters' values (start_values.hpp).
template <class S>
concept start_compound = requires(const S& s, const StartValues& v) {
  s.expand(v);
};

}  // namespace ezs
