// The vocabulary generated ontology headers are written in: owl:Thing, unions and intersections of classes,
// the XSD datatypes, the property kinds and their traits, and the type-level checks as named concepts.
//
// Kept small and free of Boost.Hana: every generated header includes it, and its cost is paid once per
// translation unit (docs/architecture.md#dependencies: the class lattice is plain inheritance plus concepts).
#pragma once

#include <concepts>
#include <cstdint>
#include <string_view>
#include <type_traits>

#include <ezskiros/dsl/condition.hpp>

namespace ezs {

/// owl:Thing. A property whose domain or range is `thing` constrains nothing (no rdfs:domain/rdfs:range).
struct thing {
  static constexpr const char* iri = "http://www.w3.org/2002/07/owl#Thing";
  static constexpr const char* curie = "owl:Thing";
};

/// Marks an absent trait (no inverse property).
struct none {};

/// Where a generated relation was written: the last parameter of the free call and of the relation members,
/// defaulted with `= {}`, so the caller's file and line are taken where the call is. One defaulted parameter
/// instead of two (`const char* file = __builtin_FILE(), unsigned line = __builtin_LINE()`, as the DSL's own
/// functions have) because a 10,000-class header declares 10,000 of them: one is cheaper for g++ to parse
/// (docs/benchmarks.md#the-generated-header-by-section). Not source_line, which the records hold: that one stays
/// an aggregate without constructors, which constant evaluation copies cheaply (dsl/records.hpp).
struct call_site {
  const char* file;
  unsigned line;
  constexpr call_site(const char* file_ = __builtin_FILE(), unsigned line_ = __builtin_LINE())
      : file(file_), line(line_) {}
};

template <class... Ts>
struct type_list {};

/// owl:unionOf: an element belongs to it when it belongs to any member.
template <class... Classes>
struct union_of {};

/// Several rdfs:domain (or rdfs:range) axioms on one property: an element must belong to all of them.
template <class... Classes>
struct intersection_of {};

/// XSD datatypes, the ranges of data properties; `values` says which C++ literals a value may be.
namespace xsd {
#define EZS_XSD_TYPE(cpp, local, kind)                                            \
  struct cpp {                                                                    \
    static constexpr const char* iri = "http://www.w3.org/2001/XMLSchema#" local; \
    static constexpr const char* curie = "xsd:" local;                            \
    static constexpr ::ezs::value_kind values = ::ezs::value_kind::kind;          \
  }
EZS_XSD_TYPE(string, "string", string);
EZS_XSD_TYPE(float_, "float", number);
EZS_XSD_TYPE(double_, "double", number);
EZS_XSD_TYPE(decimal, "decimal", number);
EZS_XSD_TYPE(int_, "int", integer);
EZS_XSD_TYPE(integer, "integer", integer);
EZS_XSD_TYPE(long_, "long", integer);
EZS_XSD_TYPE(boolean, "boolean", boolean);
EZS_XSD_TYPE(date_time, "dateTime", string);
EZS_XSD_TYPE(any_uri, "anyURI", string);
#undef EZS_XSD_TYPE
/// rdfs:Literal, or a data property without rdfs:range: any value.
struct literal {
  static constexpr const char* iri = "http://www.w3.org/2000/01/rdf-schema#Literal";
  static constexpr const char* curie = "rdfs:Literal";
  static constexpr ::ezs::value_kind values = ::ezs::value_kind::any;
};
}  // namespace xsd

enum class property_kind : std::uint8_t { object, data };

struct object_property;
struct data_property;

// ---- traits --------------------------------------------------------------------------------------------
template <class P>
using domain_t = typename P::domain;
template <class P>
using range_t = typename P::range;
template <class P>
using super_t = typename P::super;  // a type_list of the direct super-properties (empty: the base's)
template <class P>
using inverse_t = typename P::inverse;  // ezs::none when there is none (the base's)
template <class P>
inline constexpr bool functional_v = P::functional;  // false unless the property says (the base's)
/// What the values of property P must be for a subject of class C, beyond P's range: the owl:allValuesFrom
/// restrictions C inherits (`skiros:Manipulatable`: `skiros:hasA` only `skiros:TransformationPose`). The
/// generated header specializes it for each class and property a restriction applies to.
template <class P, class C>
struct value_restriction {
  using type = thing;
};
template <class P, class C>
using value_restriction_t = typename value_restriction<P, C>::type;
template <class T>
inline constexpr std::string_view iri_v = text_of(T::iri);
template <class T>
inline constexpr std::string_view curie_v = text_of(T::curie);

template <class P>
concept ObjectProperty = std::derived_from<P, object_property>;
template <class P>
concept DataProperty = std::derived_from<P, data_property>;

/// A class generated from an ontology (it belongs to a generated set).
template <class C>
concept ontology_class = requires {
  typename C::ezs_set;
  C::iri;
  C::curie;
};

// ---- subsumption ---------------------------------------------------------------------------------------
namespace detail {
/// The compiler's own test, not std::derived_from: that instantiates std::is_convertible's templates for every pair
/// of classes a check compares (2% of the compile time of 20 skills, bench/compile/instruction_counts.sh). The
/// generated classes derive publicly, and virtually from a base they reach twice, so the two agree on them.
template <class C, class Required>
struct class_is_subsumed_by : std::bool_constant<__is_base_of(Required, C)> {};
template <class C>
struct class_is_subsumed_by<C, thing> : std::true_type {};
template <class C, class... Rs>
struct class_is_subsumed_by<C, union_of<Rs...>> : std::bool_constant<(class_is_subsumed_by<C, Rs>::value || ...)> {};
template <class C, class... Rs>
struct class_is_subsumed_by<C, intersection_of<Rs...>>
    : std::bool_constant<(class_is_subsumed_by<C, Rs>::value && ...)> {};
}  // namespace detail

/// `C` is subsumed by `Required` (a class, owl:Thing, a union or an intersection of classes).
template <class C, class Required>
concept subclass_of = detail::class_is_subsumed_by<C, Required>::value;

/// class_node_of<C>: the class as data (records point at it). Lazy: only classes a skill uses, and their
/// ancestors, are instantiated. A generated class names its direct parents: `using ezs_parents = Parent;` for
/// one (no type_list specialization per class, which 10,000 classes pay for),
/// `using ezs_parents = type_list<A, B>;` for several. Every class with parents declares its own, so a class never
/// sees an ancestor's.
namespace detail {
template <class Parents>
struct as_parent_list {
  using type = type_list<Parents>;
};
template <class... Ps>
struct as_parent_list<type_list<Ps...>> {
  using type = type_list<Ps...>;
};
template <class C>
struct parent_list {
  using type = type_list<>;
};
template <class C>
requires requires {
  typename C::ezs_parents;
}
struct parent_list<C> {
  using type = typename as_parent_list<typename C::ezs_parents>::type;
};
template <class L>
struct parent_nodes;
template <class C>
constexpr class_node make_class_node();
}  // namespace detail

/// The classes of a generated set with several parents (class_join records): a header whose ontology has any
/// specializes it (elements_can_be_both, detail::classes_can_coincide).
template <class Set>
struct set_joins {
  static constexpr const class_joins* table = &no_joins;
};
template <class C>
inline constexpr class_node class_node_of = detail::make_class_node<C>();
namespace detail {
template <>
struct parent_nodes<type_list<>> {
  static constexpr const class_node* const* data = nullptr;
  static constexpr std::size_t size = 0;
};
template <class... Ps>
struct parent_nodes<type_list<Ps...>> {
  static constexpr const class_node* nodes[] = {&class_node_of<Ps>...};
  static constexpr const class_node* const* data = nodes;
  static constexpr std::size_t size = sizeof...(Ps);
};
/// The joins of C's set; none for a datatype.
template <class C>
constexpr const class_joins* joins_of() {
  if constexpr (requires { typename C::ezs_set; })
    return set_joins<typename C::ezs_set>::table;
  else
    return &no_joins;
}
template <class C>
constexpr class_node make_class_node() {
  using parents = parent_nodes<typename parent_list<C>::type>;
  return {text_of(C::curie), text_of(C::iri), parents::data, parents::size, joins_of<C>()};
}
}  // namespace detail

/// The ontology class of a DSL parameter.
template <class T>
using class_of_t = typename T::ezs_class;

// ---- the type-level checks (docs/architecture.md#readable-diagnostics: named concepts, printed with both types at the
// user's line) ---- EZS_NO_CHECKS compiles them out, for measuring what they cost; define it for a whole program or not
// at all.
#ifndef EZS_NO_CHECKS
/// The subject's class is in the property's rdfs:domain.
template <class Property, class Subject>
concept subject_in_domain = subclass_of<class_of_t<Subject>, domain_t<Property>>;

/// The object's class is in the property's rdfs:range.
template <class Property, class Object>
concept object_in_range = subclass_of<class_of_t<Object>, range_t<Property>>;

/// The object's class satisfies what the subject's class restricts the property's values to
/// (owl:allValuesFrom), e.g. a manipulatable thing hasA only poses.
template <class Property, class Subject, class Object>
concept object_allowed_for_subject =
    subclass_of<class_of_t<Object>, value_restriction_t<Property, class_of_t<Subject>>>;
#else
template <class Property, class Subject>
concept subject_in_domain = true;
template <class Property, class Object>
concept object_in_range = true;
template <class Property, class Subject, class Object>
concept object_allowed_for_subject = true;
#endif

/// `Subject.property(Object)` is a legal relation.
template <class Property, class Subject, class Object>
concept valid_relation = subject_in_domain<Property, Subject> && object_in_range<Property, Object> &&
    object_allowed_for_subject<Property, Subject, Object>;

/// `Subject.property()` names a data property the subject may have.
template <class Property, class Subject>
concept valid_data_subject = subject_in_domain<Property, Subject>;

/// Base of every generated object property (`skiros::hasA`). Not a template: one class for all of them, where a
/// base per property (`object_property<Self>`) was 5,000 instantiations in a 10,000-class header, most of g++'s
/// time for it (docs/benchmarks.md#the-generated-header-by-section). It holds the traits' defaults, which a property
/// restates only where it differs. The generated struct declares the constructor of the free-call spelling,
/// `skiros::hasA(Object, GraspPose)`: the same condition as `Object.hasA(GraspPose)`, the same checks.
struct object_property : condition {
  static constexpr property_kind kind = property_kind::object;
  using super = type_list<>;
  using inverse = none;
  static constexpr bool functional = false;

  constexpr object_property() = default;
  /// The free call's work, done here once instead of written out in each generated constructor (which passes
  /// `this`: its type names the property, so no template argument list is spelled per property).
  template <class Property, class Subject, class Object>
  constexpr object_property(const Property* /*self*/, const Subject& subject, const Object& object, call_site at)
      : condition{subject.template ezs_relate<Property>(object, at)} {}
};

/// Base of every generated data property (`skiros::ContainerState`), with the same defaults.
struct data_property {
  static constexpr property_kind kind = property_kind::data;
  using super = type_list<>;
  using inverse = none;
  static constexpr bool functional = false;
};

}  // namespace ezs
