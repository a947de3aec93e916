// A condition as a value: what `Gripper.contain(Object)`, `~c`, `a || b` evaluate to, and the sets
// `pre`, `hold`, `post` that `+=` fills. Fixed capacity, so that a description is a constant expression.
#pragma once

#include <cstddef>

#include <ezskiros/dsl/diagnostics.hpp>
#include <ezskiros/dsl/records.hpp>

namespace ezs {

/// Thrown when a description exceeds a fixed capacity at run time (at compile time it is a diagnostic).
struct capacity_exceeded {
  const char* what;
};

struct condition {
  condition_record ezs_record;

  /// The negated condition (SkiROS2's `ConditionRelation(..., False)`).
  constexpr condition operator~() const {
    condition c = *this;
    c.ezs_record.positive = !c.ezs_record.positive;
    return c;
  }
};

/// Any of several conditions (SkiROS2's or-condition): `a || b || c`.
template <std::size_t N>
struct disjunction {
  condition_record alternatives[N];
};

constexpr disjunction<2> operator||(const condition& a, const condition& b) {
  return {{a.ezs_record, b.ezs_record}};
}
template <std::size_t N>
constexpr disjunction<N + 1> operator||(const disjunction<N>& a, const condition& b) {
  disjunction<N + 1> out{};
  for (std::size_t i = 0; i < N; ++i) out.alternatives[i] = a.alternatives[i];
  out.alternatives[N] = b.ezs_record;
  return out;
}

class condition_set {
 public:
  static constexpr std::size_t capacity = 32;

  constexpr condition_set& operator+=(const condition& c) {
    push(c.ezs_record);
    return *this;
  }
  template <std::size_t N>
  constexpr condition_set& operator+=(const disjunction<N>& d) {
    condition_record head = blank_condition();
    head.kind = condition_kind::any_of;
    head.alternatives = static_cast<std::uint8_t>(N);
    head.at = d.alternatives[0].at;
    push(head);
    for (const auto& alt : d.alternatives) push(alt);
    return *this;
  }

  [[nodiscard]] constexpr std::size_t size() const { return size_; }
  [[nodiscard]] constexpr const condition_record& operator[](std::size_t i) const { return items_[i]; }
  [[nodiscard]] constexpr const condition_record* begin() const { return items_; }
  [[nodiscard]] constexpr const condition_record* end() const { return items_ + size_; }

 private:
  constexpr void push(const condition_record& r) {
    if (size_ == capacity) {
      if (__builtin_is_constant_evaluated())
        diagnostic::too_many_conditions_in_one_set__see_troubleshooting_md_capacity();
      throw capacity_exceeded{"more than 32 conditions in one set"};
    }
    items_[size_++] = r;
  }
  condition_record items_[capacity]{};
  std::size_t size_ = 0;
};

}  // namespace ezs
