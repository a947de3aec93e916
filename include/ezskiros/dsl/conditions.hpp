// Conditions that are not written as members: has-property, is-specified, on-type (SkiROS2's
// ConditionHasProperty, ConditionIsSpecified, ConditionOnType). Relations and data comparisons are members of
// parameters (generated), or free calls of the property type: `skiros::hasA(Object, GraspPose)`.
#pragma once

#include <ezskiros/dsl/param.hpp>

namespace ezs {

/// The property's type must be a subclass of the parameter's class, for on_type to narrow it.
#ifndef EZS_NO_CHECKS
template <class Type, class Parameter>
concept narrows = ontology_class<Type> && std::derived_from<Type, class_of_t<Parameter>>;
#else
template <class Type, class Parameter>
concept narrows = true;
#endif

/// The subject has some value for `Property` (object or data property).
template <class Property, class Subject>
requires subject_in_domain<Property, Subject>
constexpr condition has_property(const Subject& subject, const char* file = __builtin_FILE(),
                                 unsigned line = __builtin_LINE()) {
  condition_record r{};
  r.kind = condition_kind::has_property;
  r.property = &names_of<Property>;
  r.subject = subject.ezs_index;
  r.at = {file, line};
  return {r};
}

/// The parameter is bound (useful for an EZS_OPTIONAL one).
template <class Subject>
constexpr condition is_specified(const Subject& subject, const char* file = __builtin_FILE(),
                                 unsigned line = __builtin_LINE()) {
  condition_record r{};
  r.kind = condition_kind::is_specified;
  r.subject = subject.ezs_index;
  r.at = {file, line};
  return {r};
}

/// The element bound to the parameter is of class `Type`, a subclass of the parameter's class.
template <class Type, class Subject>
requires narrows<Type, Subject>
constexpr condition on_type(const Subject& subject, const char* file = __builtin_FILE(),
                            unsigned line = __builtin_LINE()) {
  condition_record r{};
  r.kind = condition_kind::on_type;
  r.type = &names_of<Type>;
  r.subject = subject.ezs_index;
  r.at = {file, line};
  return {r};
}

}  // namespace ezs
