// The vocabulary generated ontology headers are written in: owl:Thing, unions and intersections of classes,
// the XSD datatypes, the property kinds and their traits, and subsumption as named concepts.
//
// Kept free of the rest of the DSL and of Boost.Hana: every generated header includes it, and its cost is
// paid once per translation unit (DESIGN.md §6: the class lattice is plain inheritance plus concepts).
#pragma once

#include <concepts>
#include <cstdint>
#include <string_view>
#include <type_traits>

namespace ezs {

/// owl:Thing. A property whose domain or range is `thing` constrains nothing (no rdfs:domain/rdfs:range).
struct thing {
  static constexpr std::string_view iri = "http://www.w3.org/2002/07/owl#Thing";
  static constexpr std::string_view curie = "owl:Thing";
};

/// Marks an absent trait (no inverse property).
struct none {};

template <class... Ts>
struct type_list {};

/// owl:unionOf: an element belongs to it when it belongs to any member.
template <class... Classes>
struct union_of {};

/// Several rdfs:domain (or rdfs:range) axioms on one property: an element must belong to all of them.
template <class... Classes>
struct intersection_of {};

/// XSD datatypes, the ranges of data properties. `value_kind` says which C++ literals a value may be.
enum class value_kind : std::uint8_t { any, string, number, integer, boolean };

namespace xsd {
#define EZS_XSD_TYPE(cpp, local, kind)                                                   \
  struct cpp {                                                                           \
    static constexpr std::string_view iri = "http://www.w3.org/2001/XMLSchema#" local;   \
    static constexpr std::string_view curie = "xsd:" local;                              \
    static constexpr ::ezs::value_kind values = ::ezs::value_kind::kind;                 \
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
  static constexpr std::string_view iri = "http://www.w3.org/2000/01/rdf-schema#Literal";
  static constexpr std::string_view curie = "rdfs:Literal";
  static constexpr ::ezs::value_kind values = ::ezs::value_kind::any;
};
}  // namespace xsd

enum class property_kind : std::uint8_t { object, data };

/// Base of every generated object property (`skiros::hasA`). The derived struct carries the traits.
template <class Self>
struct object_property {
  static constexpr property_kind kind = property_kind::object;
};

/// Base of every generated data property (`skiros::ContainerState`).
template <class Self>
struct data_property {
  static constexpr property_kind kind = property_kind::data;
};

// ---- traits --------------------------------------------------------------------------------------------
template <class P>
using domain_t = typename P::domain;
template <class P>
using range_t = typename P::range;
template <class P>
using super_t = typename P::super;  // a type_list of the direct super-properties
template <class P>
using inverse_t = typename P::inverse;  // ezs::none when there is none
template <class P>
inline constexpr bool functional_v = P::functional;
template <class T>
inline constexpr std::string_view iri_v = T::iri;
template <class T>
inline constexpr std::string_view curie_v = T::curie;

template <class P>
concept ObjectProperty = std::derived_from<P, object_property<P>>;
template <class P>
concept DataProperty = std::derived_from<P, data_property<P>>;

// ---- subsumption -----------------------------------------------------------------------------------
namespace detail {
template <class C, class Required>
struct admits : std::bool_constant<std::derived_from<C, Required>> {};
template <class C>
struct admits<C, thing> : std::true_type {};
template <class C, class... Rs>
struct admits<C, union_of<Rs...>> : std::bool_constant<(admits<C, Rs>::value || ...)> {};
template <class C, class... Rs>
struct admits<C, intersection_of<Rs...>> : std::bool_constant<(admits<C, Rs>::value && ...)> {};
}  // namespace detail

/// `C` is subsumed by `Required` (a class, owl:Thing, a union or an intersection of classes).
template <class C, class Required>
concept subclass_of = detail::admits<C, Required>::value;

}  // namespace ezs

namespace ezs {

/// The ontology class of a DSL parameter (or of anything that names one with `ezs_class`).
template <class T>
using class_of_t = typename T::ezs_class;

/// The subject's class is in the property's rdfs:domain.
template <class Property, class Subject>
concept subject_in_domain = subclass_of<class_of_t<Subject>, domain_t<Property>>;

/// The object's class is in the property's rdfs:range.
template <class Property, class Object>
concept object_in_range = subclass_of<class_of_t<Object>, range_t<Property>>;

/// `Subject.property(Object)` is a legal relation.
template <class Property, class Subject, class Object>
concept valid_relation = ObjectProperty<Property> && subject_in_domain<Property, Subject> &&
                         object_in_range<Property, Object>;

/// `Subject.property()` names a data property the subject may have.
template <class Property, class Subject>
concept valid_data_subject = DataProperty<Property> && subject_in_domain<Property, Subject>;

}  // namespace ezs
