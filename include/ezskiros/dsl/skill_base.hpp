// What every skill has, whatever its parameters: the parameter table the parameter macros fill, and the
// condition sets `pre`, `hold`, `post` that description() fills.
#pragma once

#include <concepts>
#include <cstddef>
#include <string_view>
#include <type_traits>

#include <ezskiros/dsl/condition.hpp>

namespace ezs {

class skill_base;

/// The part of a parameter the checks see. Not polymorphic: a compile-time check that blames a parameter finds
/// its declared type by its tag (param_tag.hpp) and calls the report_* member of that type, so that the compiler
/// prints the parameter object and its type (docs/architecture.md#readable-diagnostics), and only the parameters
/// of a skill that has a finding get report members instantiated.
class param_base {
 public:
  skill_base* ezs_owner;
  int ezs_index;

  constexpr param_base(skill_base* owner, const param_record& record);
  param_base(const param_base&) = delete;
  param_base& operator=(const param_base&) = delete;

 protected:
  constexpr ~param_base() = default;
};

class skill_base {
 public:
  static constexpr std::size_t max_params = 32;
  static constexpr std::size_t max_term_relations = 8;

  condition_set pre;   // must hold before the skill starts (inferred parameters are grounded from these)
  condition_set hold;  // must hold on every tick while it runs
  condition_set post;  // holds after success

  skill_base(const skill_base&) = delete;  // parameters point at their owner
  skill_base& operator=(const skill_base&) = delete;
  /// Deleted, not absent: `if (skill)` or `out << skill` would otherwise convert a skill of one parameter through
  /// that parameter's lookup conversion (EZS_PARAM_, declared and never defined), and the program fail to link.
  operator bool() const = delete;  // a skill is no truth value: docs/troubleshooting.md#skill-as-bool

  [[nodiscard]] constexpr std::size_t param_count() const { return param_count_; }
  [[nodiscard]] constexpr const param_base& param(std::size_t i) const { return *params_[i]; }
  [[nodiscard]] constexpr const param_record* param_records() const { return records_; }
  [[nodiscard]] constexpr std::size_t term_relation_count() const { return term_relation_count_; }
  [[nodiscard]] constexpr const term_relation_record* term_relations() const { return term_relations_; }

  /// Called by `Relation.relates(Src, Dst)` in description().
  constexpr void ezs_add_term_relation(const term_relation_record& r) {
    if (term_relation_count_ == max_term_relations) {
      if (__builtin_is_constant_evaluated())
        diagnostic::too_many_term_relations_in_one_skill__see_troubleshooting_md_capacity();
      throw capacity_exceeded{"more than 8 relations given as terms in one skill"};
    }
    term_relations_[term_relation_count_++] = r;
  }

  /// Called by ezs::lock, ezs::consume and ezs::unspecify in description(): parameter `index` gets `option`.
  constexpr void ezs_set_option(int index, std::uint8_t option) {
    records_[index].options = static_cast<std::uint8_t>(records_[index].options | option);
  }

  /// Called by ezs::make_required, make_optional, make_inferred: an extending skill changes a base parameter's kind.
  constexpr void ezs_set_kind(int index, param_kind kind) { records_[index].kind = kind; }

  /// Called by param_base's constructor, for each parameter in declaration order: the index is the parameter's
  /// identity in condition records. The skill keeps the parameter's one record (ezs_set_option and ezs_set_kind
  /// change it), so the parameter keeps none: constant evaluation copied it twice per parameter.
  constexpr int ezs_register(const param_base* p, const param_record& record) {
    if (param_count_ == max_params) {
      if (__builtin_is_constant_evaluated())
        diagnostic::too_many_parameters_in_one_skill__see_troubleshooting_md_capacity();
      throw capacity_exceeded{"more than 32 parameters in one skill"};
    }
    params_[param_count_] = p;
    records_[param_count_] = record;
    return static_cast<int>(param_count_++);
  }

 protected:
  constexpr skill_base() = default;
  constexpr ~skill_base() = default;

 private:
  const param_base* params_[max_params]{};
  param_record records_[max_params]{};
  std::size_t param_count_ = 0;
  term_relation_record term_relations_[max_term_relations]{};
  std::size_t term_relation_count_ = 0;
};

constexpr param_base::param_base(skill_base* owner, const param_record& record)
    : ezs_owner(owner), ezs_index(owner->ezs_register(this, record)) {}

/// The CRTP base of a skill description: `struct Pick : ezs::Skill<Pick> { ... }`.
template <class Self>
struct Skill : skill_base {};

/// A skill description type: derived from ezs::Skill (directly or through another skill), with a name and a
/// constexpr description(). std::is_base_of_v rather than std::derived_from, whose std::is_convertible templates
/// every skill instantiated again (0.8 million instructions each on g++, bench/compile/instruction_counts.sh).
template <class S>
concept skill_description = std::is_base_of_v<skill_base, S> && requires(S& s) {
  { S::name } -> std::convertible_to<std::string_view>;
  s.description();
};

}  // namespace ezs
