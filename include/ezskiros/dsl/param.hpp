// Skill parameters: EZS_REQUIRED / EZS_INFERRED / EZS_OPTIONAL(Type, Name) declare a member `Name` whose type
// carries the parameter's name (a tag type), its ontology class and its kind. The members that write
// conditions (`Gripper.at(StartPose)`, `Gripper.ContainerState() == "Empty"`) come from the generated
// ontology header's relation surface.
#pragma once

#include <cstdint>
#include <string_view>
#include <type_traits>

#include <ezskiros/dsl/diagnostics.hpp>
#include <ezskiros/dsl/skill_base.hpp>
#include <ezskiros/onto/vocabulary.hpp>

namespace ezs {

namespace detail {
template <class V>
constexpr value_kind kind_of_value() {
  using T = std::remove_cvref_t<V>;
  if constexpr (std::is_same_v<T, bool>)
    return value_kind::boolean;
  else if constexpr (std::is_integral_v<T>)
    return value_kind::integer;
  else if constexpr (std::is_floating_point_v<T>)
    return value_kind::number;
  else
    return value_kind::string;
}
template <class V>
concept literal_like =
    std::is_arithmetic_v<std::remove_cvref_t<V>> || std::is_convertible_v<const V&, std::string_view>;
}  // namespace detail

/// A value of C++ type `V` may be written for a data property whose range is `Datatype`: a string literal for
/// xsd:string, a number for xsd:float (an integer too), an integer for xsd:int, bool for xsd:boolean.
#ifndef EZS_NO_CHECKS
template <class V, class Datatype>
concept value_of_datatype = detail::literal_like<V> &&
    (Datatype::values == value_kind::any || detail::kind_of_value<V>() == Datatype::values ||
     (Datatype::values == value_kind::number && detail::kind_of_value<V>() == value_kind::integer));

/// <, <=, >, >= need a numeric datatype.
template <class Datatype>
concept ordered_datatype = Datatype::values == value_kind::number || Datatype::values == value_kind::integer ||
                           Datatype::values == value_kind::any;
#else
template <class V, class Datatype>
concept value_of_datatype = detail::literal_like<V>;
template <class Datatype>
concept ordered_datatype = true;
#endif

template <class V>
constexpr literal_value to_literal(const V& v) {
  literal_value out{};
  out.kind = detail::kind_of_value<V>();
  if constexpr (std::is_same_v<std::remove_cvref_t<V>, bool>)
    out.boolean = v;
  else if constexpr (std::is_arithmetic_v<std::remove_cvref_t<V>>)
    out.number = static_cast<double>(v);
  else if constexpr (std::is_convertible_v<const V&, const char*>)
    out.text = text_of(v);  // a string literal: not counted by a call per character (records.hpp)
  else
    out.text = std::string_view(v);
  return out;
}

/// A literal written for a data property whose range is `Datatype`. The converting constructor is where the
/// value's C++ type is checked: a mismatch reads "no known conversion from 'int' to
/// 'typed_value<ezs::xsd::string>'", naming both types.
template <class Datatype>
struct typed_value {
  literal_value value{};
  template <class V>
  requires value_of_datatype<V, Datatype>
  constexpr typed_value(const V& v) : value(to_literal(v)) {}  // NOLINT(google-explicit-constructor): literals
};

/// `Subject.Property()`: a data property of a parameter, to compare with a literal. The operators are
/// non-templates, so that a wrong value type is one clear candidate, not a list of templates.
template <class Property, class SubjectClass>
struct data_ref {
  using value_type = typed_value<range_t<Property>>;
  int subject;
  source_line at = no_source_line;

  constexpr condition compare(compare_op op, const literal_value& v) const {
    return {make_data_condition(subject, &names_of<Property>, Property::functional,
                                &diagnostic::on_condition_v<Property, SubjectClass, range_t<Property>>, op, v, at)};
  }

  // Members rather than hidden friends: a member operator== gets no reversed C++20 candidate, which g++ 12
  // would report instead of the real one.
  constexpr condition operator==(value_type v) const { return compare(compare_op::eq, v.value); }
  constexpr condition operator!=(value_type v) const { return compare(compare_op::ne, v.value); }
  constexpr condition operator<(value_type v) const requires ordered_datatype<range_t<Property>> {
    return compare(compare_op::lt, v.value);
  }
  constexpr condition operator<=(value_type v) const requires ordered_datatype<range_t<Property>> {
    return compare(compare_op::le, v.value);
  }
  constexpr condition operator>(value_type v) const requires ordered_datatype<range_t<Property>> {
    return compare(compare_op::gt, v.value);
  }
  constexpr condition operator>=(value_type v) const requires ordered_datatype<range_t<Property>> {
    return compare(compare_op::ge, v.value);
  }
};

/// Parameters whose values are ontology terms rather than world-model elements (SkiROS2's WmSetRelation takes
/// the relation to set as a parameter): `EZS_REQUIRED(ezs::property_term, Relation)`.
struct property_term {
  static constexpr const char* iri = "http://www.w3.org/2002/07/owl#ObjectProperty";
  static constexpr const char* curie = "owl:ObjectProperty";
};
struct class_term {
  static constexpr const char* iri = "http://www.w3.org/2002/07/owl#Class";
  static constexpr const char* curie = "owl:Class";
};

template <class T>
concept xsd_datatype = requires {
  T::values;
  T::curie;
};

/// What a parameter may be declared as: an ontology class (its values are elements), an XSD datatype (its
/// values are literals), ezs::class_term or ezs::property_term.
template <class T>
concept parameter_type =
    ontology_class<T> || xsd_datatype<T> || std::same_as<T, class_term> || std::same_as<T, property_term>;

template <class T>
constexpr param_type param_type_of() {
  if constexpr (ontology_class<T>)
    return param_type::element;
  else if constexpr (xsd_datatype<T>)
    return param_type::literal;
  else if constexpr (std::same_as<T, class_term>)
    return param_type::class_term;
  else
    return param_type::property_term;
}

namespace detail {
struct no_relations {};

/// What an ezs::property_term parameter can say in description(): its value is a property that relates the
/// value of `subject` to the value of `object` (wm_set_relation's `Relation.relates(Src, Dst)`). The launch checks
/// hold the property's domain and range against the elements given (docs/launch-checks.md). Only a property
/// term has it, so it never hides a generated relation member of the same name.
template <class Self>
struct term_relations {
  template <class S, class O>
  requires requires(const S& s, const O& o) {
    s.ezs_index;
    o.ezs_index;
  }
  constexpr void relates(const S& subject, const O& object, const char* file = __builtin_FILE(),
                         unsigned line = __builtin_LINE()) const {
    const Self& self = static_cast<const Self&>(*this);
    self.ezs_owner->ezs_add_term_relation({self.ezs_index, subject.ezs_index, object.ezs_index, {file, line}});
  }
};

template <class Self, class Class>
struct relations_of {
  using type = no_relations;
};
template <class Self>
struct relations_of<Self, property_term> {
  using type = term_relations<Self>;
};
template <class Self, class Class>
requires ontology_class<Class>
struct relations_of<Self, Class> {
  using type = typename Class::ezs_set::template surface<Self>;
};
}  // namespace detail

/// What a parameter whose values are of class `Class` can say in conditions: the generated relation members
/// (`Gripper.at(StartPose)`), shared by every parameter of that class. One instantiation per class, not per
/// parameter: with thousands of properties, instantiating the members once per parameter was most of g++'s
/// compile time (docs/benchmarks.md). A failed check names it: `subject_in_domain<skiros::contain,
/// ezs::subject<skiros::Product>>`.
template <class Class>
class subject : public param_base, public detail::relations_of<subject<Class>, Class>::type {
 public:
  using ezs_class = Class;

  /// Used by the generated relation members: `Subject.property(object)`.
  template <class Property, class Object>
  constexpr condition ezs_relate(const Object& object, call_site at) const {
    return {make_condition(condition_kind::relation, ezs_index, object.ezs_index, &names_of<Property>, nullptr,
                           Property::functional, &diagnostic::on_condition_v<Property, Class, class_of_t<Object>>,
                           {at.file, at.line})};
  }
  /// Used by the generated data members: `Subject.property()`.
  template <class Property>
  constexpr data_ref<Property, Class> ezs_data(call_site at) const {
    return {ezs_index, {at.file, at.line}};
  }

  /// Public, with the destructor: EZS_PARAM_ initializes this base of an aggregate param from the skill's class.
  constexpr subject(skill_base* owner, const param_record& record) : param_base(owner, record) {}
  constexpr ~subject() = default;
};

/// What may be a parameter's default (`EZS_REQUIRED(ezs::xsd::float_, Duration, 0.0)`): a literal of its
/// datatype, a property (`skiros::contain{}`) for an ezs::property_term, a class (`ezs::type<C>`) for an
/// ezs::class_term. An element parameter has none: SkiROS2's `Element("sumo:Object")` is its class, not a value
/// (docs/troubleshooting.md#default-value).
template <class V, class Class>
concept default_value_for = (xsd_datatype<Class> && value_of_datatype<V, Class>) ||
                            (std::same_as<Class, property_term> && (ObjectProperty<V> || DataProperty<V>)) ||
                            (std::same_as<Class, class_term> && requires { typename V::ezs_term; });

namespace detail {
/// A parameter's record, as EZS_PARAM_ writes it: a template over the parameter's class only, so that the
/// parameters of one class share one instantiation (param has no constructor of its own, see there).
template <class Class>
constexpr param_record record_for(std::string_view name, param_kind kind, const char* file, unsigned line) {
  return {.name = name,
          .kind = kind,
          .type = param_type_of<Class>(),
          .options = 0,
          .has_default = false,
          .cls = &class_node_of<Class>,
          .at = {file, line},
          .default_literal = {},
          .default_term = nullptr};
}
/// Checked where the parameter is declared, by the static_assert EZS_PARAM_ writes: a constraint here would be
/// reported by g++ only as "could not convert {...}", and at the skill's first use rather than at its line.
template <class Class, class V>
constexpr param_record with_default(param_record r, const V& v) {
  r.has_default = true;
  if constexpr (!default_value_for<V, Class>)
    return r;
  else if constexpr (xsd_datatype<Class>)
    r.default_literal = to_literal(v);
  else if constexpr (std::same_as<Class, property_term>)
    r.default_term = &names_of<V>;
  else
    r.default_term = &names_of<typename V::ezs_term>;
  return r;
}
template <class Class, class V>
constexpr param_record record_for(std::string_view name, param_kind kind, const char* file, unsigned line,
                                  const V& default_value) {
  return with_default<Class>(record_for<Class>(name, kind, file, line), default_value);
}
}  // namespace detail

/// A parameter of kind `Kind`, named by `Tag::name`, whose values are elements of ontology class `Class` (or
/// literals of an XSD datatype, or ontology terms).
///
/// An aggregate: EZS_PARAM_ initializes its subject<Class> base with the parameter's record (record_for), so it has
/// no constructor of its own. Every parameter is its own type, and a constructor per parameter type was one more
/// function for the compilers to instantiate per parameter, checks on or off (bench/compile/instruction_counts.sh).
template <class Tag, class Class, param_kind Kind>
requires parameter_type<Class>
class param final : public subject<Class> {
 public:
  using ezs_class = Class;
  using ezs_tag = Tag;
  static constexpr param_kind ezs_kind = Kind;

  // Blame this parameter (docs/architecture.md#readable-diagnostics): called on a skill object's member by the
  // check that found it (check.hpp). g++ prints the Tag (`Pick::ezs_param_GraspPose`), clang the object.
  constexpr void report_unlinked_inferred_parameter() const {
    diagnostic::
        inferred_parameter_is_not_linked_to_a_required_or_optional_one__see_troubleshooting_md_unlinked_inferred();
  }
  // About one condition: its blame names the property and both classes (diagnostics.hpp); clang prints the
  // parameter too ('&skill.Gripper->report_contradiction(...)').
  constexpr void report_contradiction(const condition_record& c) const {
    if (c.blame == nullptr) diagnostic::condition_is_both_asserted_and_negated__see_troubleshooting_md_contradiction();
    c.blame->contradiction();
  }
  constexpr void report_functional_conflict(const condition_record& c) const {
    if (c.blame == nullptr)
      diagnostic::functional_property_has_two_values_for_one_subject__see_troubleshooting_md_functional_conflict();
    c.blame->functional_conflict();
  }
  constexpr void report_duplicate_name() const {
    diagnostic::parameter_name_declared_twice__see_troubleshooting_md_duplicate_parameter();
  }
  constexpr void report_generated_not_optional() const {
    diagnostic::generated_parameter_must_be_optional__see_troubleshooting_md_generate_not_optional();
  }
};

/// Distinguishes a skill's parameters at compile time: a parameter is found by the line it was declared on and
/// the length of its file's name (free where it is declared, a builtin where it is looked up; hashing the name
/// cost clang++ 12% of the skill library's compile time).
template <unsigned Line, std::size_t FileLength>
struct line_tag {};

/// What each parameter's conversion function converts its skill to (EZS_PARAM_): a pointer to a function from
/// its line_tag to its tag type. Never called; calling a skill with a line_tag selects it (param_tag.hpp).
template <class Tag, unsigned Line, std::size_t FileLength>
using param_key = Tag (*)(line_tag<Line, FileLength>);

namespace detail {
/// Finds a parameter's tag type by its line among the conversion functions of `S` and of the skills it extends.
/// Every EZS_PARAM_ makes it a friend, so that parameters declared in a private section are found too.
struct param_lookup {
  template <class S, unsigned Line, std::size_t FileLength>
  static auto tag(const S& s, line_tag<Line, FileLength> l) -> decltype(s(l));
};
}  // namespace detail

}  // namespace ezs

/// Declares a parameter. The name is written once: it names the member, the tag type and the string.
/// __FILE__/__LINE__, not __builtin_LINE(): in a default member initializer the latter is the constructor's line.
///
/// How compile-time checks find a parameter they found in a trace by its line (one parameter per line): each
/// parameter declares a conversion of its skill to a param_key, a pointer to a function from its line_tag to its
/// tag type, so that calling the skill with a line_tag (param_lookup) selects that conversion as a surrogate call
/// function and yields the tag type. Conversion functions rather than:
/// - static member functions, because those of a skill extending another (deriving from it) would hide its base's
///   parameters, while a conversion function hides only one to the same type;
/// - hidden friends (what this was), because every friend of one name in one namespace is one overload set, and g++
///   and clang++ compare each new friend with all before it, which made parsing quadratic in the parameters of a
///   translation unit (docs/benchmarks.md, "Compile time against the description size K x M").
/// The conversion is declared, never defined: it is only named in unevaluated operands. Limitation: a skill
/// extending another, with a parameter on the same line as one of the base's, in a file whose name has the same
/// length, makes the lookup ambiguous (docs/skiros2-idioms.md#extending-a-description). What follows the name is
/// the default value, if any.
#define EZS_PARAM_(kind, Type, Name, ...)                                                              \
  struct ezs_param_##Name {                                                                            \
    static constexpr ::std::string_view name{#Name, sizeof(#Name) - 1};                                \
    using type = Type;                                                                                 \
    using ezs_declared = ::ezs::param<ezs_param_##Name, Type, ::ezs::param_kind::kind>;                \
  };                                                                                                   \
  friend struct ::ezs::detail::param_lookup;                                                           \
  operator ::ezs::param_key<ezs_param_##Name, __LINE__, sizeof(__FILE__) - 1>() const;                 \
  __VA_OPT__(EZS_CHECK_DEFAULT_(Type, __VA_ARGS__);)                                                   \
  ::ezs::param<ezs_param_##Name, Type, ::ezs::param_kind::kind> Name {                                 \
    {                                                                                                  \
      this, ::ezs::detail::record_for<Type>(ezs_param_##Name::name, ::ezs::param_kind::kind, __FILE__, \
                                            __LINE__ __VA_OPT__(, __VA_ARGS__))                        \
    }                                                                                                  \
  }

#define EZS_CHECK_DEFAULT_(Type, ...)                                                                       \
  static_assert(::ezs::default_value_for<::std::remove_cvref_t<decltype(__VA_ARGS__)>, Type>,               \
                "ezskiros: a parameter's default must be a literal of its datatype, a property for an "     \
                "ezs::property_term or ezs::type<C> for an ezs::class_term; an element parameter has none " \
                "(see docs/troubleshooting.md#default-value)")

/// A parameter the caller must bind: `EZS_REQUIRED(Type, Name)`, or with a default value that holds when the
/// caller binds nothing, `EZS_REQUIRED(ezs::xsd::float_, Duration, 0.0)` (SkiROS2's addParam with a value).
#define EZS_REQUIRED(Type, ...) EZS_PARAM_(required, Type, __VA_ARGS__)
/// A parameter the caller may bind (a default value may follow the name, as for EZS_REQUIRED).
#define EZS_OPTIONAL(Type, ...) EZS_PARAM_(optional, Type, __VA_ARGS__)
/// A parameter the skill manager grounds from the pre-conditions (SkiROS2 auto-parametrisation).
#define EZS_INFERRED(Type, Name) EZS_PARAM_(inferred, Type, Name)
/// The robot the skill manager runs the skill on: SkiROS2 adds this parameter, `Robot` of ParamTypes.System, to
/// every skill. The skill manager binds it (docs/skiros2-idioms.md#the-robot); no caller, remap or pre-condition
/// needs to.
#define EZS_ROBOT(Type, Name) EZS_PARAM_(robot, Type, Name)
