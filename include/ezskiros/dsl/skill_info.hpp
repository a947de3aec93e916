// A skill type's description as a constant: the one skill record. What a parent's compile-time checks know
// about a child, what the launch checks trace, and what the executor knows about a skill. One per skill
// type, built by the same constexpr description() the compiler checks.
#pragma once

#include <cstddef>
#include <string_view>

#include <ezskiros/dsl/description_rules.hpp>
#include <ezskiros/dsl/skill_base.hpp>

namespace ezs {

struct skill_info;

/// The tree rules' findings (tree_rules.hpp), as the compile-time check names them. Not bound-twice and
/// remap-clash: child<> refuses those where they are written (bindings_apply_together, child_checks.hpp).
enum class tree_rule : std::uint8_t {
  none,
  unprovided,             // unprovided-parameter
  incompatible,           // incompatible-classes
  sibling_contradiction,  // sibling-contradiction
  unset_key,              // unset-key
  retry_count,            // retry-count
  latch                   // latch
};

/// The first tree-rule finding in a compound skill's `expand() const`, kept in its skill_info: EZS_SKILL_CHECK
/// passes it as a template argument to the diagnostic (tree_diagnostics.hpp), so g++ prints the names and the
/// line it leads to as template arguments and clang the same as call arguments. A structural type for that:
/// pointers to skill records of static storage and indices, no strings.
struct tree_problem {
  tree_rule rule = tree_rule::none;
  const skill_info* child = nullptr;  // the child's record (an unset's keeps its key); retry_count: none
  int param = -1;                     // the child's parameter
  unsigned line = 0;                  // where the child<> (the unset, the retry_on_fail) is written
  int parent_param = -1;              // incompatible: the parent's parameter; unprovided: the closest name, or -1
  const skill_info* other = nullptr;  // sibling_contradiction: the earlier sibling; unset_key: the closest child
  int other_param = -1;               // unset_key: that child's parameter closest to the key, or -1
  int condition = -1;                 // sibling_contradiction: the child's pre-condition
  int retries = 0;                    // retry_count: the count written
};

/// A read-only run of records (std::span without its header's compile cost).
template <class T>
struct record_span {
  const T* items = nullptr;
  std::size_t count = 0;
  [[nodiscard]] constexpr std::size_t size() const { return count; }
  [[nodiscard]] constexpr const T& operator[](std::size_t i) const { return items[i]; }
  [[nodiscard]] constexpr const T* begin() const { return items; }
  [[nodiscard]] constexpr const T* end() const { return items + count; }
};

/// A skill's record. It points at the records of the skill's described object (described_v): copying them into
/// arrays of its own cost both compilers more than the checks that read them (bench/compile/instruction_counts.sh).
struct skill_info {
  std::string_view name;
  std::size_t param_count = 0;
  const param_record* params = nullptr;
  std::size_t set_sizes[3]{};
  const condition_record* sets[3]{};
  std::size_t term_relation_count = 0;
  const term_relation_record* term_relations = nullptr;
  /// What the tree rules found in `expand() const`, for a static compound skill whose checks are on.
  tree_problem tree{};

  /// The parameter called `n`, or -1.
  [[nodiscard]] constexpr int param_index(std::string_view n) const {
    for (std::size_t i = 0; i < param_count; ++i)
      if (same_text(params[i].name, n)) return static_cast<int>(i);
    return -1;
  }
  [[nodiscard]] constexpr record_span<param_record> parameters() const { return {params, param_count}; }
  [[nodiscard]] constexpr record_span<condition_record> set(condition_set_id id) const {
    const auto k = static_cast<std::size_t>(id);
    return {sets[k], set_sizes[k]};
  }
  /// The view the rules of description_rules.hpp run on.
  [[nodiscard]] constexpr description_view view() const {
    return {params, param_count, {sets[0], sets[1], sets[2]}, {set_sizes[0], set_sizes[1], set_sizes[2]}};
  }
};

namespace detail {
/// Runs the tree rules on S's `expand() const` (check.hpp defines it, after the rules): the first finding, or
/// none for a skill without a static tree.
template <class S>
constexpr tree_problem first_tree_problem(const S& skill, const skill_info& info);

/// A skill object whose description() has run, as a constant: the records skill_info_v points at.
template <class S>
struct described final : S {
  constexpr described() { this->description(); }
};
template <class S>
inline constexpr described<S> described_v{};

/// A described skill object's record, without its tree: one function for every skill type, so that a skill costs the
/// compilers an evaluation of it and no instantiation of its own (bench/compile/instruction_counts.sh).
constexpr skill_info record_of(const skill_base& skill, std::string_view name) {
  skill_info info;
  info.name = name;
  info.param_count = skill.param_count();
  info.params = skill.param_records();
  info.set_sizes[0] = skill.pre.size();
  info.sets[0] = skill.pre.begin();
  info.set_sizes[1] = skill.hold.size();
  info.sets[1] = skill.hold.begin();
  info.set_sizes[2] = skill.post.size();
  info.sets[2] = skill.post.begin();
  info.term_relation_count = skill.term_relation_count();
  info.term_relations = skill.term_relations();
  return info;
}

/// A static compound skill's record (tree.hpp's skill_info_v<S> for static_compound S): with what the tree rules
/// found in its tree. constexpr, not consteval: as the initializer of skill_info_v, a consteval call costs clang 14
/// more (80 million instructions of the skill library's 1.8 billion, bench/compile/instruction_counts.sh).
template <class S>
constexpr skill_info make_compound_info() {
  skill_info info = record_of(described_v<S>, S::name);
  info.tree = first_tree_problem(described_v<S>, info);
  return info;
}
}  // namespace detail

/// The constant description of skill type S. A static compound skill's adds what the tree rules found
/// (tree.hpp); every other skill's is the same non-template function's record.
template <class S>
inline constexpr skill_info skill_info_v = detail::record_of(detail::described_v<S>, S::name);

}  // namespace ezs
