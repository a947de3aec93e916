// The trace of a skill description as plain records: what the compiler checks (consteval), what the
// launcher checks at launch, and what the skill manager executes. Literal types only, no allocation.
//
// A condition record and what it holds (literal_value, source_line, record_text) have no default member
// initializers and no member with a constructor: value-initialized, they are all zeros, and a skill's condition
// sets hold 32 of them whatever it uses (condition.hpp). clang 14 initializes an array's unused elements in
// constant evaluation one by one when the element type has a default member initializer or a constructor, and
// not at all when its value-initialization is zeros (bench/compile/instruction_counts.sh measures the
// difference on 20 skills). A condition's builder starts from blank_condition().
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace ezs {

namespace diagnostic {
struct condition_blame;  // diagnostics.hpp
}  // namespace diagnostic

/// Which C++ literals a value of an XSD datatype may be written as.
enum class value_kind : std::uint8_t { any, string, number, integer, boolean };

/// required, optional and inferred as in SkiROS2; robot: SkiROS2's ParamTypes.System parameter `Robot`, which the
/// skill manager binds to the robot it runs (EZS_ROBOT).
enum class param_kind : std::uint8_t { required, optional, inferred, robot };

/// Where a parameter or condition was written (`__builtin_FILE()`/`__builtin_LINE()`: clang 14 with
/// libstdc++ 12 has no std::source_location).
/// No default member initializers (see the top of this file): whatever holds one initializes it, to
/// no_source_line or from `__builtin_FILE()`, so that `file` is never null where it is read.
struct source_line {
  const char* file;
  unsigned line;
};
/// Where nothing was recorded: no file name, line 0.
inline constexpr source_line no_source_line{"", 0};

/// A class with several parents as the IRIs of every class it is subsumed by, itself included: where two classes
/// that do not subsume each other meet. IRIs rather than class nodes, so that no class's node needs the nodes of
/// the joins (nor, through theirs, of their ancestors): the generated header writes them as `const char*`.
struct class_join {
  const char* const* ancestors;
  std::size_t ancestor_count;
};
/// The joins of one ontology.
struct class_joins {
  const class_join* items;
  std::size_t count;
};
/// No joins: what a class of an ontology without classes of several parents points at. An object rather than a
/// null pointer, so that no test compares an address (constant evaluation under g++ with ASan cannot: see
/// same_entity).
inline constexpr class_joins no_joins{nullptr, 0};

/// A class of the compiled ontology as data: its names and its direct super-classes. Records point at these,
/// so subsumption over records (at compile time and at launch) walks the same lattice the C++ types encode.
struct class_node {
  std::string_view curie;
  std::string_view iri;
  const class_node* const* parents = nullptr;
  std::size_t parent_count = 0;
  /// The classes of its ontology with several parents (ezs::set_joins), where two classes that do not subsume
  /// each other meet (elements_can_be_both).
  const class_joins* joins = &no_joins;
};

/// Equal names or IRIs. In constant evaluation std::string_view's == is libstdc++'s char_traits loop, two calls
/// of lt() per character, which both compilers interpret call by call: that was most of clang's time for a
/// compound skill's tree checks, which compare IRIs and parameter names pairwise, and 4% of g++'s for the skill
/// library (bench/compile/instruction_counts.sh). A character loop still costs about 30,000 instructions per
/// character, so two equal IRIs of 50 characters cost 1.7 million; the compilers' own ways are cheaper:
/// - g++ folds __builtin_memcmp over two string literals (the generated IRIs and CURIEs, parameter names) in one
///   step, but not over a remap's fixed_string or an array built in the evaluation: __builtin_constant_p asks
///   whether it folds, and the others get a loop without calls from the last character (the IRIs of one ontology
///   share their namespace and differ at the end).
/// - clang evaluates __builtin_memcmp character by character from the first, so it first compares the last
///   character, and takes two views of the same characters (one generated name, read through two records) as
///   equal without reading them: __builtin_constant_p(pa == pb) is false for pointers clang cannot compare in
///   constant evaluation (two string literals).
constexpr bool same_text(std::string_view a, std::string_view b) {
  const std::size_t n = a.size();
  if (n != b.size()) return false;
  if (n == 0) return true;
  const char* pa = a.data();
  const char* pb = b.data();
#if defined(__clang__)
  if (__builtin_constant_p(pa == pb) && pa == pb) return true;
  return pa[n - 1] == pb[n - 1] && __builtin_memcmp(pa, pb, n) == 0;
#else
  if (!__builtin_is_constant_evaluated() || __builtin_constant_p(__builtin_memcmp(pa, pb, n)))
    return __builtin_memcmp(pa, pb, n) == 0;
  for (std::size_t i = n; i-- > 0;)
    if (pa[i] != pb[i]) return false;
  return true;
#endif
}

/// The text of a NUL-terminated string, as std::string_view's constructor from `const char*` would give it, but
/// measured by __builtin_strlen, which both compilers fold in constant evaluation: libstdc++'s constructor counts
/// the characters with a call of eq() each there. The generated ontology gives each IRI and CURIE as a
/// `const char*`, and every class and property a skill uses is measured once: 3% of the skill library's compile
/// time (bench/compile/instruction_counts.sh).
constexpr std::string_view text_of(const char* s) {
  return {s, __builtin_strlen(s)};
}

/// A std::string_view without a constructor (see the top of this file): what a literal's text is held as.
struct record_text {
  const char* chars;
  std::size_t size;
  constexpr operator std::string_view() const { return size == 0 ? std::string_view() : std::string_view(chars, size); }
  constexpr record_text& operator=(std::string_view s) {
    chars = s.data();
    size = s.size();
    return *this;
  }
  friend constexpr bool operator==(const record_text& a, const record_text& b) { return same_text(a, b); }
  friend constexpr bool operator==(const record_text& a, std::string_view b) { return same_text(a, b); }
};

/// Reflexive, transitive subsumption over class nodes (both non-null), by IRI (see same_entity).
constexpr bool is_subclass(const class_node* sub, const class_node* super) {
  if (same_text(sub->iri, super->iri)) return true;
  for (std::size_t i = 0; i < sub->parent_count; ++i)
    if (is_subclass(sub->parents[i], super)) return true;
  return false;
}

/// Whether an element can be of both classes. A world-model element has one class, so it is of both when that
/// class is below both: one class is a subclass of the other, or a class with several parents is a subclass of
/// each (cora:Robot is a sumo:Agent and a sumo:Device).
constexpr bool joins_meet(const class_joins* joins, std::string_view a, std::string_view b) {
  for (std::size_t i = 0; i < joins->count; ++i) {
    const class_join& j = joins->items[i];
    bool below_a = false, below_b = false;
    for (std::size_t k = 0; k < j.ancestor_count; ++k) {
      const std::string_view up = text_of(j.ancestors[k]);
      below_a = below_a || same_text(up, a);
      below_b = below_b || same_text(up, b);
    }
    if (below_a && below_b) return true;
  }
  return false;
}
constexpr bool elements_can_be_both(const class_node* a, const class_node* b) {
  return is_subclass(a, b) || is_subclass(b, a) || joins_meet(a->joins, a->iri, b->iri) ||
         joins_meet(b->joins, a->iri, b->iri);
}

/// What a parameter's values are: elements of the world model, literals, or terms of the ontology.
enum class param_type : std::uint8_t { element, literal, class_term, property_term };

/// A literal a data condition compares with, typed by the C++ value the user wrote.
struct literal_value {
  value_kind kind;   // value_kind::any when zero
  bool boolean;      // boolean
  double number;     // number, integer
  record_text text;  // value_kind::string
  friend constexpr bool operator==(const literal_value&, const literal_value&) = default;
};

struct entity_names;

/// No default member initializers, though its std::string_view has a constructor (see the top of this file):
/// clang initializes each of a skill's 32 parameter records one by one whatever, and does less for each without
/// them. A builder starts from blank_param().
struct param_record {
  std::string_view name;
  param_kind kind;       // required when zero
  param_type type;       // element when zero
  std::uint8_t options;  // param_option bits (ezs::lock, ezs::consume, ezs::unspecify)
  /// EZS_REQUIRED(Type, Name, value): SkiROS2's addParam default, the value the parameter has when nothing binds
  /// it: default_literal, or (term parameters) the class or property default_term. A flag rather than a null
  /// test of default_term: constant evaluation under ASan cannot compare inline variables' addresses (see
  /// same_entity).
  bool has_default;
  const class_node* cls;  // element: its class; literal: its XSD datatype
  source_line at;
  literal_value default_literal;
  const entity_names* default_term;
};

/// A parameter record before its builder fills it: a required element parameter with no name, class or default.
constexpr param_record blank_param() {
  param_record r{};
  r.at = no_source_line;
  return r;
}

/// SkiROS2's ParamOptions, as bits of param_record::options: what the skill manager does with the parameter
/// (docs/skiros2-idioms.md#paramoptions).
enum param_option : std::uint8_t { option_lock = 1, option_consume = 2, option_unspecify = 4 };

/// A description's "parameter `property` (an ezs::property_term) relates `subject` to `object`": the relation
/// a skill such as wm_set_relation writes, checked against the property's domain and range where the values
/// are known (docs/launch-checks.md#relations-given-as-terms).
struct term_relation_record {
  int property = -1;
  int subject = -1;
  int object = -1;
  source_line at = no_source_line;
};

/// The CURIE and IRI of a class or property, one object per entity: records point at it, which keeps them
/// small (constant evaluation copies them) and makes "the same property" a pointer comparison.
struct entity_names {
  std::string_view curie;
  std::string_view iri;
};
template <class T>
inline constexpr entity_names names_of{text_of(T::curie), text_of(T::iri)};

/// The same class or property (both non-null). By IRI, not by address: under -fsanitize=address g++ does not
/// fold comparisons of inline variables' addresses (not even with null) in constant expressions.
constexpr bool same_entity(const entity_names* a, const entity_names* b) {
  return same_text(a->iri, b->iri);
}

/// SkiROS2's condition kinds: ConditionRelation, ConditionProperty, ConditionHasProperty, ConditionIsSpecified,
/// ConditionOnType, AbstractConditionRelation, ConditionGenerate; any_of is the DSL's or-condition.
enum class condition_kind : std::uint8_t {
  relation,
  data,
  has_property,
  is_specified,
  on_type,
  any_of,
  abstract_relation,
  generate
};
enum class compare_op : std::uint8_t { eq, ne, lt, le, gt, ge };

/// No default member initializers (see the top of this file): a builder starts from blank_condition().
struct condition_record {
  condition_kind kind;           // relation when zero
  bool positive;                 // false: negated with ~
  bool functional;               // the property is owl:FunctionalProperty
  compare_op op;                 // data (eq when zero)
  std::uint8_t alternatives;     // any_of: the records that follow and belong to it
  bool from_option;              // added by ezs::lock & co.: the warnings on written ones skip it
  int subject;                   // parameter index, -1 for none
  int object;                    // parameter index (relation, abstract_relation), -1 for none
  const entity_names* property;  // relation, abstract_relation, data, has_property
  const entity_names* type;      // on_type: the class the parameter must have
  literal_value value;           // data
  source_line at;
  /// Names the property and classes in a compile-time diagnostic about this condition (diagnostics.hpp).
  const diagnostic::condition_blame* blame;
};

/// A condition record before its builder fills it: a positive relation with no subject, no object, no property.
constexpr condition_record blank_condition() {
  condition_record r{};
  r.positive = true;
  r.subject = -1;
  r.object = -1;
  r.at = no_source_line;
  return r;
}

/// A condition record from what its builder knows. The builders are templates instantiated for every parameter
/// type and property (`Subject.contain(Object)`, `ezs::on_type<C>(P)`); each holds one call of this function
/// instead of filling a blank_condition() field by field, which both compilers instantiated again in every one
/// (clang++ most: bench/compile/instruction_counts.sh).
constexpr condition_record make_condition(condition_kind kind, int subject, int object, const entity_names* property,
                                          const entity_names* type, bool functional,
                                          const diagnostic::condition_blame* blame, source_line at) {
  condition_record r = blank_condition();
  r.kind = kind;
  r.subject = subject;
  r.object = object;
  r.property = property;
  r.type = type;
  r.functional = functional;
  r.blame = blame;
  r.at = at;
  return r;
}

/// A data condition's record (`Subject.Property() op value`), as make_condition.
constexpr condition_record make_data_condition(int subject, const entity_names* property, bool functional,
                                               const diagnostic::condition_blame* blame, compare_op op,
                                               const literal_value& value, source_line at) {
  condition_record r = make_condition(condition_kind::data, subject, -1, property, nullptr, functional, blame, at);
  r.op = op;
  r.value = value;
  return r;
}

}  // namespace ezs
