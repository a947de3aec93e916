// The checks of a child's remaps and specifies, where they are written (`ezs::child<Place>(...)`): the name
// must be one of the child's parameters (the diagnostic names the closest one and lists them all), and the
// value must fit that parameter (classes that can hold for one element, the right datatype or term).
#pragma once

#include <string_view>
#include <type_traits>
#include <utility>

#include <ezskiros/dsl/fixed_string.hpp>
#include <ezskiros/dsl/param.hpp>
#include <ezskiros/dsl/param_tag.hpp>
#include <ezskiros/dsl/skill_info.hpp>

namespace ezs {

namespace detail {

constexpr std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::size_t row[64]{};
  if (b.size() >= 64) return a == b ? 0 : 64;
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const bool same = (a[i - 1] | 0x20) == (b[j - 1] | 0x20);  // case-insensitive
      const std::size_t best = diagonal + (same ? 0 : 1);
      row[j] =
          best < row[j - 1] + 1 ? (best < up + 1 ? best : up + 1) : (row[j - 1] + 1 < up + 1 ? row[j - 1] + 1 : up + 1);
      diagonal = up;
    }
  }
  return row[b.size()];
}

/// The index of the parameter among `params[0..count)` whose name is closest to `name` (-1 if there is none).
constexpr int closest_among(const param_record* params, std::size_t count, std::string_view name) {
  int best = -1;
  std::size_t best_distance = ~std::size_t{0};
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t d = edit_distance(name, params[i].name);
    if (d < best_distance) {
      best_distance = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

/// The index of the parameter of `info` whose name is closest to `name` (-1 if it has none); the exact match
/// is found first, so the edit distances are only computed for a name that is wrong.
constexpr int closest_param(const skill_info& info, std::string_view name) {
  if (const int exact = info.param_index(name); exact >= 0) return exact;
  return closest_among(info.params, info.param_count, name);
}

/// The parameter of `d` whose name is a typo away from `name` (an edit distance of at most a third of its
/// length, and at least 1), or -1: the "did you mean" of a required child parameter that nothing provides.
constexpr int similar_param(const description_view& d, std::string_view name) {
  const int best = closest_among(d.params, d.param_count, name);
  const std::size_t limit = name.size() / 3 > 1 ? name.size() / 3 : 1;
  return best >= 0 && edit_distance(name, d.params[best].name) <= limit ? best : -1;
}

/// The index of `Child`'s parameter `Name`, or -1: one constant per child and name, however often it is bound.
template <class Child, fixed_string Name>
inline constexpr int child_param_index_v = skill_info_v<Child>.param_index(Name.view());

template <class Child, std::size_t... I>
type_list<typename param_tag<Child, static_cast<int>(I)>::type...> tags_of(std::index_sequence<I...>);

template <class V>
using specify_value_t = std::decay_t<V>;

}  // namespace detail

/// All of `Child`'s parameters, as their tag types.
template <class Child>
using param_tags_t = decltype(detail::tags_of<Child>(std::make_index_sequence<skill_info_v<Child>.param_count>{}));

/// The parameter of `Child` named closest to `Name`.
template <class Child, fixed_string Name>
using closest_param_t =
    typename detail::param_tag<Child, detail::closest_param(skill_info_v<Child>, Name.view())>::type;

/// The lookup of a remap's or specify's name among a child's parameters. Its template arguments are the
/// diagnostic when the name is unknown: the name written, the child, the closest parameter, all of them.
template <fixed_string Name, class Child, class ClosestParameter, class AllParameters>
struct child_parameter_lookup {
  static constexpr bool found = detail::child_param_index_v<Child, Name> >= 0;
};

/// See docs/troubleshooting.md#names_a_parameter_of.
template <fixed_string Name, class Child, class ClosestParameter, class AllParameters>
concept parameter_named = child_parameter_lookup<Name, Child, ClosestParameter, AllParameters>::found;

/// `Name` is a parameter of `Child`.
template <class Child, fixed_string Name>
concept names_a_parameter_of = parameter_named<Name, Child, closest_param_t<Child, Name>, param_tags_t<Child>>;

/// The declared type of `Child`'s parameter `Name` (an ontology class, XSD datatype or term type).
template <class Child, fixed_string Name>
using child_param_type_t = typename detail::param_tag<Child, detail::child_param_index_v<Child, Name>>::type::type;

/// What a remap or specify binds, as a type (printed by name in diagnostics): a parameter (checked by its
/// class), a class, a property, or a literal.
struct binds_a_parameter {};
struct binds_a_class {};
struct binds_a_property {};
struct binds_a_literal {};
struct binds_a_configured_value {};  // LaunchConfig::get<C>: checked as a C

namespace detail {
template <class V>
struct bound_value_of {
  using type = binds_a_literal;
};
template <class V>
requires requires {
  typename V::ezs_tag;
}
struct bound_value_of<V> {
  using type = binds_a_parameter;
};
template <class V>
requires requires {
  typename V::ezs_term;
}
struct bound_value_of<V> {
  using type = binds_a_class;
};
template <class V>
requires(ObjectProperty<V> || DataProperty<V>) struct bound_value_of<V> {
  using type = binds_a_property;
};
template <class V>
requires requires {
  typename V::ezs_configured;
}
struct bound_value_of<V> {
  using type = binds_a_configured_value;
};
/// The type the bound value is checked as: a parameter's class, else the value's own type.
template <class V>
struct checked_type {
  using type = V;
};
template <class V>
requires requires {
  typename V::ezs_tag;
}
struct checked_type<V> {
  using type = class_of_t<V>;
};
template <class V>
requires requires {
  typename V::ezs_configured;
}
struct checked_type<V> {
  using type = typename V::ezs_configured;
};

/// Some class with several parents (the sets' joins) is below both A and B.
template <class A, class B>
struct meet_below : std::bool_constant<joins_meet(joins_of<A>(), iri_v<A>, iri_v<B>) ||
                                       joins_meet(joins_of<B>(), iri_v<A>, iri_v<B>)> {};
/// An element can belong to both classes (it has one class, below both): one is a subclass of the other (tested
/// as class_is_subsumed_by tests it), or they meet below (elements_can_be_both over records). The joins are
/// looked at only when neither subsumes the other.
template <class A, class B>
inline constexpr bool classes_can_coincide = std::conditional_t<
    __is_base_of(A, B) || __is_base_of(B, A), std::true_type,
    std::conditional_t<ontology_class<A> && ontology_class<B>, meet_below<A, B>, std::false_type>>::value;

template <class Kind, class Value, class ChildParameterType>
struct binding_check;
template <class ParentClass, class ChildClass>
struct binding_check<binds_a_parameter, ParentClass, ChildClass> {
  static constexpr bool fits = classes_can_coincide<ParentClass, ChildClass>;
};
template <class Class, class ChildType>
struct binding_check<binds_a_class, Class, ChildType> {
  static constexpr bool fits = std::same_as<ChildType, class_term>;
};
template <class Property, class ChildType>
struct binding_check<binds_a_property, Property, ChildType> {
  static constexpr bool fits = std::same_as<ChildType, property_term>;
};
template <class V, class ChildType>
struct binding_check<binds_a_literal, V, ChildType> {
  static constexpr bool fits = value_of_datatype<V, ChildType>;
};
// A configured value read as a C: an element of a class that can coincide with the child's, a literal of the
// child's datatype, or a term of the child's kind.
template <class C, class ChildType>
struct binding_check<binds_a_configured_value, C, ChildType> {
  static constexpr bool fits = (ontology_class<C> && ontology_class<ChildType>)
                                   ? classes_can_coincide<C, ChildType>
                                   : (std::same_as<C, ChildType> || std::same_as<ChildType, xsd::literal>);
};
}  // namespace detail

/// The bound value fits the child's parameter: a parameter whose class can coincide with the child's (one is
/// a subclass of the other), a class for an ezs::class_term, a property for an ezs::property_term, a literal
/// of its datatype, a configured value read as one of these (LaunchConfig::get<C>). See
/// docs/troubleshooting.md#binding_fits.
template <class Kind, class Value, class ChildParameterType>
concept binding_fits = detail::binding_check<Kind, Value, ChildParameterType>::fits;

template <class Arg, class Child>
concept binding_value_fits = binding_fits < typename detail::bound_value_of<typename Arg::value_type>::type,
typename detail::checked_type<typename Arg::value_type>::type, child_param_type_t < Child, Arg::name >> ;

namespace detail {
template <class Arg>
concept binding_argument = requires {
  Arg::child_param;
  Arg::name;
};
}  // namespace detail

// ---- relations given as terms (`Relation.relates(Src, Dst)` in the child's description) --------------------
namespace detail {
/// The position among a child<>'s arguments of the one that binds the child parameter `name`, or -1.
template <class... Args>
constexpr int argument_for(std::string_view name) {
  constexpr std::string_view names[] = {std::string_view(), Args::child_param...};
  for (std::size_t i = 1; i < sizeof...(Args) + 1; ++i)
    if (same_text(names[i], name)) return static_cast<int>(i) - 1;
  return -1;
}
template <int I, class T, class... Ts>
struct nth_type {
  using type = typename nth_type<I - 1, Ts...>::type;
};
template <class T, class... Ts>
struct nth_type<0, T, Ts...> {
  using type = T;
};

/// The class of an element a remap or specify binds to a parent parameter; none for anything else.
template <class V>
struct bound_element_class {
  using type = none;
};
template <class V>
requires requires {
  typename V::ezs_tag;
  typename V::ezs_class;
}
struct bound_element_class<V> {
  using type = typename V::ezs_class;
};
template <class V>
requires requires {
  typename V::ezs_configured;
} && ontology_class<typename V::ezs_configured>
struct bound_element_class<V> {
  using type = typename V::ezs_configured;
};

struct unconstrained_property {
  using domain = thing;
  using range = thing;
};

/// Term relation R of `Child` with the child<> arguments `Args`: the property when a specify fixes it to an
/// object property, and the classes of the parent parameters its subject and object are bound to. `checkable`
/// only when all three are known here; otherwise the launch check decides (term-relation).
template <bool Exists, class Child, std::size_t R, class... Args>
struct term_relation_binding_of {  // the child declares no relation R: nothing to check, nothing computed
  using checked_property = unconstrained_property;
  using checked_subject = thing;
  using checked_object = thing;
};
template <class Child, std::size_t R, class... Args>
struct term_relation_binding_of<true, Child, R, Args...> {
  static constexpr const skill_info& info = skill_info_v<Child>;
  static constexpr int p = argument_for<Args...>(info.params[info.term_relations[R].property].name);
  static constexpr int s = argument_for<Args...>(info.params[info.term_relations[R].subject].name);
  static constexpr int o = argument_for<Args...>(info.params[info.term_relations[R].object].name);
  template <int I>
  using value_t = std::conditional_t<(I >= 0), typename nth_type<(I >= 0 ? I : 0), Args...>::type::value_type, none>;
  using property = value_t<p>;
  using subject = typename bound_element_class<value_t<s>>::type;
  using object = typename bound_element_class<value_t<o>>::type;
  static constexpr bool checkable = p >= 0 && s >= 0 && o >= 0 && ObjectProperty<property> &&
                                    !std::same_as<subject, none> && !std::same_as<object, none>;
  // What the concepts below see: the real types, or (not checkable here) a relation that constrains nothing,
  // so that the check is a plain conjunction and a failure prints its types.
  using checked_property = std::conditional_t<checkable, property, unconstrained_property>;
  using checked_subject = std::conditional_t<checkable, subject, thing>;
  using checked_object = std::conditional_t<checkable, object, thing>;
};
template <class Child, std::size_t R, class... Args>
using term_relation_binding =
    term_relation_binding_of<(R < skill_info_v<Child>.term_relation_count), Child, R, Args...>;
}  // namespace detail

/// The subject of a relation given as a term is in that property's domain, the object in its range and in
/// what the subject's class allows: `specify<"Relation">(cora::robotPart{})` with `Src` bound to a Product
/// fails here, naming the property and both classes (docs/troubleshooting.md#term-relation).
template <class Property, class SubjectClass>
concept term_subject_in_domain = subclass_of<SubjectClass, domain_t<Property>>;
template <class Property, class ObjectClass>
concept term_object_in_range = subclass_of<ObjectClass, range_t<Property>>;
template <class Property, class SubjectClass, class ObjectClass>
concept term_object_allowed_for_subject = subclass_of<ObjectClass, value_restriction_t<Property, SubjectClass>>;

/// One relation, its classes as template arguments so that a failure prints them.
template <class Property, class SubjectClass, class ObjectClass>
concept term_relation_fits = term_subject_in_domain<Property, SubjectClass> &&
    term_object_in_range<Property, ObjectClass> && term_object_allowed_for_subject<Property, SubjectClass, ObjectClass>;

/// Every relation `Child` declares with `relates` (the first two; skills declare one), for the arguments of
/// one child<> call.
template <class Child, class... Args>
concept term_relations_fit =
    term_relation_fits < typename detail::term_relation_binding<Child, 0, Args...>::checked_property,
typename detail::term_relation_binding<Child, 0, Args...>::checked_subject,
    typename detail::term_relation_binding<Child, 0, Args...>::checked_object >
        &&term_relation_fits<typename detail::term_relation_binding<Child, 1, Args...>::checked_property,
                             typename detail::term_relation_binding<Child, 1, Args...>::checked_subject,
                             typename detail::term_relation_binding<Child, 1, Args...>::checked_object>;

// ---- the bindings of one child<> call together -------------------------------------------------------------
/// How often one child<> call binds the child's parameter `ChildParameter` (a tag type: it names the child and
/// the parameter). Its template arguments are the diagnostic (docs/troubleshooting.md#bound-twice).
template <class ChildParameter, int TimesBound>
struct child_parameter_bindings {
  static constexpr bool once = TimesBound <= 1;
};
/// The child's parameter `ChildParameter` is bound to the parent's `ParentParameter`, alone or not: in the same
/// call `AlsoBoundBy` is too, by another remap, or left unbound and matched to it by name, since remaps of one
/// child apply together (docs/troubleshooting.md#remap-clash). `Alone` is decided by index, not by the tags: a
/// tag is none where its lookup is ambiguous (two parameters declared on one line).
template <class ChildParameter, class ParentParameter, class AlsoBoundBy, bool Alone>
struct parent_parameter_binding {
  static constexpr bool alone = Alone;
};

/// See docs/troubleshooting.md#bound-twice.
template <class Bindings>
concept bound_once = Bindings::once;
/// See docs/troubleshooting.md#remap-clash.
template <class Binding>
concept binds_its_parent_parameter_alone = Binding::alone;

namespace detail {
/// The parent parameter a remap or specify binds (its tag type), or none.
template <class V>
struct bound_parent_tag {
  using type = none;
};
template <class V>
requires requires {
  typename V::ezs_tag;
}
struct bound_parent_tag<V> {
  using type = typename V::ezs_tag;
};

/// A parameter tag's name; none's is empty.
template <class Tag>
inline constexpr std::string_view tag_name_v = Tag::name;
template <>
inline constexpr std::string_view tag_name_v<none>{};

/// The first binding of a child<> call that does not apply alone: `arg` binds child parameter `param`, which
/// the call binds `times` times, or whose parent parameter child parameter `also` binds too (-1: none).
struct binding_finding {
  int arg = -1;
  int param = -1;
  int times = 1;
  int also = -1;
};
/// `params[i]`: the child parameter binding i binds; `parents[i]`: the parent parameter it binds (empty: none, a
/// constant); `same_name[i]`: the child's parameter of that parent parameter's name (-1: none), which is matched
/// to it by name when no binding binds it (remaps of one child apply together).
constexpr binding_finding first_binding_finding(const int* params, const std::string_view* parents,
                                                const int* same_name, std::size_t count) {
  const auto times_bound = [&](int p) {
    int n = 0;
    for (std::size_t i = 0; i < count; ++i) n += params[i] == p ? 1 : 0;
    return n;
  };
  for (std::size_t i = 0; i < count; ++i)
    if (const int n = times_bound(params[i]); n > 1) return {static_cast<int>(i), params[i], n, -1};
  for (std::size_t i = 0; i < count; ++i) {
    if (parents[i].empty()) continue;
    for (std::size_t j = 0; j < count; ++j)
      if (j != i && params[j] != params[i] && same_text(parents[j], parents[i]))
        return {static_cast<int>(i), params[i], 1, params[j]};
    if (same_name[i] >= 0 && same_name[i] != params[i] && times_bound(same_name[i]) == 0)
      return {static_cast<int>(i), params[i], 1, same_name[i]};
  }
  return {};
}

/// The bindings of one child<> call, and the two types their diagnostics print (none where all is well: the
/// parameters' tags are looked up only for a binding that is wrong).
template <class Child, class... Args>
struct call_bindings {
  static constexpr int params[] = {child_param_index_v<Child, Args::name>...};
  static constexpr std::string_view parents[] = {
      tag_name_v<typename bound_parent_tag<typename Args::value_type>::type>...};
  static constexpr int same_name[] = {
      std::is_same_v<typename bound_parent_tag<typename Args::value_type>::type, none>
          ? -1
          : skill_info_v<Child>.param_index(tag_name_v<typename bound_parent_tag<typename Args::value_type>::type>)...};
  static constexpr binding_finding found = first_binding_finding(params, parents, same_name, sizeof...(Args));
  using arg = typename nth_type<found.arg >= 0 ? found.arg : 0, Args...>::type;
  using child_parameter = typename param_tag<Child, found.param>::type;
  using bindings = child_parameter_bindings<child_parameter, found.times>;
  using parent_binding = parent_parameter_binding<
      child_parameter,
      std::conditional_t<(found.also >= 0), typename bound_parent_tag<typename arg::value_type>::type, none>,
      typename param_tag<Child, found.also>::type, (found.also < 0)>;
};
}  // namespace detail

/// The remaps and specifies of one child<> call apply together: each child parameter bound once, each parent
/// parameter bound to one child parameter (with EZS_NO_CHECKS: any).
#ifndef EZS_NO_CHECKS
template <class Child, class... Args>
concept bindings_apply_together = bound_once<typename detail::call_bindings<Child, Args...>::bindings> &&
    binds_its_parent_parameter_alone<typename detail::call_bindings<Child, Args...>::parent_binding>;
#else
template <class Child, class... Args>
concept bindings_apply_together = true;
#endif

/// Whether the declaration of `Child`'s parameter `Name` is found by its line: `ChildParameter` is its tag type,
/// none where a skill extending another declares a parameter on the same line as one of the base's (the lookup
/// is ambiguous). The bound value is checked against the declared type, so such a parameter cannot be bound.
template <class Child, fixed_string Name, class ChildParameter>
struct child_parameter_declaration {
  static constexpr bool found_by_its_line = !std::is_same_v<ChildParameter, none>;
};

/// See docs/troubleshooting.md#declared_on_a_line_of_its_own.
template <class Child, fixed_string Name>
concept declared_on_a_line_of_its_own =
    child_parameter_declaration<Child, Name, closest_param_t<Child, Name>>::found_by_its_line;

/// A remap or specify that is valid for `Child` (with EZS_NO_CHECKS: any remap or specify).
#ifndef EZS_NO_CHECKS
template <class Arg, class Child>
concept child_argument_of = detail::binding_argument<Arg> && names_a_parameter_of<Child, Arg::name> &&
    declared_on_a_line_of_its_own<Child, Arg::name> && binding_value_fits<Arg, Child>;
#else
template <class Arg, class Child>
concept child_argument_of = detail::binding_argument<Arg>;
#endif

}  // namespace ezs
