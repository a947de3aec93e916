// The whole-description rules, written once as constexpr functions over trace records
// (docs/architecture.md#one-rule-set): the compiler runs them on every skill at compile time; the launcher runs them on
// traces at launch. Each rule tells a Reporter what it found; the reporter decides what that means at its stage.
#pragma once

#include <cstddef>
#include <cstdint>

#include <ezskiros/dsl/records.hpp>

namespace ezs {

enum class condition_set_id : std::uint8_t { pre, hold, post };

/// A view of one skill's description: its parameters and its three condition sets.
struct description_view {
  const param_record* params;
  std::size_t param_count;
  const condition_record* sets[3];
  std::size_t set_sizes[3];
};

namespace rules {

/// Negations fold into polarity so that `x == v` and `x != v`, `x < v` and `x >= v` compare as opposites.
struct normalized {
  compare_op op;
  bool positive;
};
constexpr normalized normalize(const condition_record& c) {
  switch (c.op) {
    case compare_op::ne:
      return {compare_op::eq, !c.positive};
    case compare_op::ge:
      return {compare_op::lt, !c.positive};
    case compare_op::gt:
      return {compare_op::le, !c.positive};
    default:
      return {c.op, c.positive};
  }
}

/// Whether two conditions say the same thing (polarity aside) about the subjects and objects given: a child's
/// condition read in its parent's terms (tree_rules.hpp) without copying the record.
constexpr bool same_statement_as(const condition_record& a, int a_subject, int a_object, const condition_record& b,
                                 int b_subject, int b_object) {
  if (a.kind != b.kind || a_subject != b_subject) return false;
  switch (a.kind) {
    case condition_kind::relation:
    case condition_kind::abstract_relation:
      return a_object == b_object && same_entity(a.property, b.property);
    case condition_kind::data:
      return same_entity(a.property, b.property) && normalize(a).op == normalize(b).op && a.value == b.value;
    case condition_kind::has_property:
      return same_entity(a.property, b.property);
    case condition_kind::is_specified:
    case condition_kind::generate:
      return true;
    case condition_kind::on_type:
      return same_entity(a.type, b.type);
    case condition_kind::any_of:
      return false;
  }
  return false;
}

constexpr bool same_statement(const condition_record& a, const condition_record& b) {
  return same_statement_as(a, a.subject, a.object, b, b.subject, b.object);
}

constexpr bool polarity(const condition_record& c) {
  return c.kind == condition_kind::data ? normalize(c).positive : c.positive;
}

/// The index of the top-level record after record i of a set (past the alternatives of an any_of).
constexpr std::size_t next_top_level(const condition_record* set, std::size_t i) {
  return set[i].kind == condition_kind::any_of ? i + 1 + set[i].alternatives : i + 1;
}

/// Calls f(index) for each top-level record of a set (the alternatives of an any_of are skipped).
template <class F>
constexpr void for_each_top_level(const condition_record* set, std::size_t n, F&& f) {
  for (std::size_t i = 0; i < n; i = next_top_level(set, i)) f(i);
}

/// The most parameters, and top-level conditions of one set, the rules look at: twice what a skill holds
/// (skill_base::max_params, condition_set::capacity; check.hpp asserts it), so the bound never cuts a description.
inline constexpr std::size_t max_compared = 64;

/// A name's size and its first and last characters, folded into one integer: two names with different keys
/// differ, and most names of one skill have different keys, so the rules compare integers where they compared
/// text (each comparison a call the compilers pay for in constant evaluation).
constexpr std::uint32_t name_key(std::string_view name) {
  const std::size_t size = name.size();
  if (size == 0) return 0;
  const char* text = name.data();  // not front()/back(): two calls more per name
  return static_cast<std::uint32_t>(size << 16) ^ static_cast<std::uint32_t>(static_cast<unsigned char>(text[0]) << 8) ^
         static_cast<unsigned char>(text[size - 1]);
}

/// One of 64 bits for an integer key (Knuth's multiplicative hash, the top six bits of the 32-bit product): a rule
/// marks each key's bit and compares records only where two keys share one.
constexpr std::uint64_t key_bit(std::uint32_t key) {
  return std::uint64_t{1} << ((key * std::uint32_t{2654435761u}) >> 26);
}

/// A parameter name declared twice (a derived skill redeclaring a base skill's parameter). Each name's key marks a
/// bit; only a name whose bit is marked already is compared with the names before it, where comparing every pair of
/// names was most of what the rules cost a skill of 20 parameters (bench/compile/instruction_counts.sh). Reports
/// each later parameter with the first one of its name, as the pairwise comparison did.
template <class Reporter>
constexpr void duplicate_names(const description_view& d, Reporter& report) {
  const std::size_t n = d.param_count < max_compared ? d.param_count : max_compared;
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string_view name = d.params[i].name;
    const std::uint32_t key = name_key(name);
    const std::uint64_t bit = key_bit(key);
    if ((seen & bit) != 0)
      for (std::size_t j = 0; j < i; ++j)
        if (name_key(d.params[j].name) == key && same_text(d.params[j].name, name)) {
          report.duplicate_name(static_cast<int>(i), static_cast<int>(j));
          break;
        }
    seen |= bit;
  }
}

/// An inferred parameter must be connected, through positive relations of the pre-conditions (directly or via
/// other parameters), to a required or optional one: otherwise grounding has nothing to start from. The parameters
/// are bits of one integer (max_compared is 64), and the anchored set grows along the relations until a pass adds
/// nothing: integers where a union-find's arrays cost constant evaluation more than a skill's few passes do.
template <class Reporter>
constexpr void unlinked_inferred(const description_view& d, Reporter& report) {
  static_assert(max_compared <= 64, "one bit per parameter");
  const std::size_t n = d.param_count < max_compared ? d.param_count : max_compared;
  std::uint64_t inferred = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (d.params[i].kind == param_kind::inferred) inferred |= std::uint64_t{1} << i;
  if (inferred == 0) return;  // most skills have none
  const std::uint64_t all = n == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << n) - 1;
  std::uint64_t anchored = all & ~inferred;
  const condition_record* pre = d.sets[0];
  for (bool grew = true; grew && (anchored & inferred) != inferred;) {
    grew = false;
    for_each_top_level(pre, d.set_sizes[0], [&](std::size_t i) {
      const condition_record& c = pre[i];
      if (c.kind != condition_kind::relation || !c.positive || c.subject < 0 || c.object < 0) return;
      if (static_cast<std::size_t>(c.subject) >= n || static_cast<std::size_t>(c.object) >= n) return;
      const std::uint64_t ends = std::uint64_t{1} << c.subject | std::uint64_t{1} << c.object;
      if ((anchored & ends) == 0 || (anchored & ends) == ends) return;
      anchored |= ends;
      grew = true;
    });
  }
  for (std::size_t i = 0; i < n; ++i)
    if ((inferred & ~anchored) >> i & 1) report.unlinked_inferred(static_cast<int>(i));
}

/// The same condition asserted and negated in one set, and two values of a functional property for one
/// subject in one set.
template <class Reporter>
constexpr void contradictions(const description_view& d, Reporter& report) {
  // Only conditions of one kind about one subject can contradict each other. Their kinds and subjects are read
  // into an array once, so that the pairs compare integers: constant evaluation of this rule, reading two records
  // per pair, was most of what the rules cost per skill (bench/compile/instruction_counts.sh).
  for (int s = 0; s < 3; ++s) {
    const condition_record* set = d.sets[s];
    const std::size_t n = d.set_sizes[s];
    std::size_t top[max_compared]{};  // the top-level records (not the alternatives of an any_of)
    int key[max_compared]{};          // their kind and subject
    std::size_t m = 0;
    for (std::size_t i = 0; i < n && m < max_compared; i = next_top_level(set, i), ++m) {
      top[m] = i;
      key[m] = static_cast<int>(set[i].kind) << 16 ^ set[i].subject;
    }
    for (std::size_t x = 1; x < m; ++x)
      for (std::size_t y = 0; y < x; ++y) {
        if (key[x] != key[y]) continue;
        const std::size_t i = top[x];
        const std::size_t j = top[y];
        const condition_record& a = set[i];
        const condition_record& b = set[j];
        if (same_statement(a, b) && polarity(a) != polarity(b)) {
          report.contradiction(static_cast<condition_set_id>(s), static_cast<int>(j), static_cast<int>(i));
          continue;
        }
        const bool functional_pair =
            a.functional && b.functional && a.positive && b.positive && same_entity(a.property, b.property);
        if (!functional_pair) continue;
        const bool differ = (a.kind == condition_kind::relation && a.object != b.object) ||
                            (a.kind == condition_kind::data && a.op == compare_op::eq && b.op == compare_op::eq &&
                             !(a.value == b.value));
        if (differ)
          report.functional_conflict(static_cast<condition_set_id>(s), static_cast<int>(j), static_cast<int>(i));
      }
  }
}

/// A post-condition `generate(P)` on a parameter that is not EZS_OPTIONAL: a required parameter is given by the
/// caller and an inferred one grounded before the skill starts, so neither is an element the skill creates.
template <class Reporter>
constexpr void generated_not_optional(const description_view& d, Reporter& report) {
  const condition_record* post = d.sets[2];
  for_each_top_level(post, d.set_sizes[2], [&](std::size_t i) {
    const condition_record& c = post[i];
    if (c.kind != condition_kind::generate || !c.positive || c.subject < 0) return;
    if (d.params[c.subject].kind != param_kind::optional) report.generated_not_optional(static_cast<int>(i));
  });
}

template <class Reporter>
constexpr void all(const description_view& d, Reporter& report) {
  duplicate_names(d, report);
  unlinked_inferred(d, report);
  contradictions(d, report);
  generated_not_optional(d, report);
}

}  // namespace rules
}  // namespace ezs
