// The trace of a skill description as plain records: what the compiler checks (consteval), what the
// launcher checks at launch, and what the skill manager executes. Literal types only, no allocation.
#pragma once

#include <cstdint>
#include <string_view>

namespace ezs {

/// Which C++ literals a value of an XSD datatype may be written as.
enum class value_kind : std::uint8_t { any, string, number, integer, boolean };

enum class param_kind : std::uint8_t { required, optional, inferred };

/// Where a parameter or condition was written (`__builtin_FILE()`/`__builtin_LINE()`: clang 14 with
/// libstdc++ 12 has no std::source_location).
struct source_line {
  const char* file = "";
  unsigned line = 0;
};

struct param_record {
  std::string_view name;
  param_kind kind = param_kind::required;
  std::string_view class_curie;
  std::string_view class_iri;
  source_line at;
};

/// The CURIE and IRI of a class or property, one object per entity: records point at it, which keeps them
/// small (constant evaluation copies them) and makes "the same property" a pointer comparison.
struct entity_names {
  std::string_view curie;
  std::string_view iri;
};
template <class T>
inline constexpr entity_names names_of{T::curie, T::iri};

enum class condition_kind : std::uint8_t { relation, data, has_property, is_specified, on_type, any_of };
enum class compare_op : std::uint8_t { eq, ne, lt, le, gt, ge };

/// A literal a data condition compares with, typed by the C++ value the user wrote.
struct literal_value {
  value_kind kind = value_kind::any;
  bool boolean = false;   // boolean
  double number = 0;      // number, integer
  std::string_view text;  // value_kind::string
  friend constexpr bool operator==(const literal_value&, const literal_value&) = default;
};

struct condition_record {
  condition_kind kind = condition_kind::relation;
  bool positive = true;                  // false: negated with ~
  bool functional = false;               // the property is owl:FunctionalProperty
  compare_op op = compare_op::eq;        // data
  std::uint8_t alternatives = 0;         // any_of: the records that follow and belong to it
  int subject = -1;                      // parameter index
  int object = -1;                       // parameter index (relation)
  const entity_names* property = nullptr;  // relation, data, has_property
  const entity_names* type = nullptr;      // on_type: the class the parameter must have
  literal_value value;                   // data
  source_line at;
};

}  // namespace ezs
