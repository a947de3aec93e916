// Conditions that are not written as members: has-property, is-specified, on-type, abstract relations and
// generate (SkiROS2's ConditionHasProperty, ConditionIsSpecified, ConditionOnType, AbstractConditionRelation,
// ConditionGenerate). Relations and data comparisons are members of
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
  return {make_condition(condition_kind::has_property, subject.ezs_index, -1, &names_of<Property>, nullptr, false,
                         nullptr, {file, line})};
}

/// The parameter is bound (useful for an EZS_OPTIONAL one).
template <class Subject>
constexpr condition is_specified(const Subject& subject, const char* file = __builtin_FILE(),
                                 unsigned line = __builtin_LINE()) {
  return {make_condition(condition_kind::is_specified, subject.ezs_index, -1, nullptr, nullptr, false, nullptr,
                         {file, line})};
}

/// The element bound to the parameter is of class `Type`, a subclass of the parameter's class.
template <class Type, class Subject>
requires narrows<Type, Subject>
constexpr condition on_type(const Subject& subject, const char* file = __builtin_FILE(),
                            unsigned line = __builtin_LINE()) {
  return {make_condition(condition_kind::on_type, subject.ezs_index, -1, nullptr, &names_of<Type>, false, nullptr,
                         {file, line})};
}

/// The ontology relates the classes of the two elements by `Property` (SkiROS2's AbstractConditionRelation):
/// `abstract_relation<skiros::hasA>(Robot, Gripper)` holds when a class of the robot's (one it is a subclass or
/// a super-class of) has a restriction on skiros:hasA (`cora:Robot ⊑ skiros:hasA some sumo:Device`) whose
/// class is one of the gripper's. It asks the ontology, not the scene: "can a robot have a gripper", not "does
/// this robot have this gripper". Checked like `Subject.property(Object)`: domain, range, owl:allValuesFrom.
template <class Property, class Subject, class Object>
requires valid_relation<Property, Subject, Object>
constexpr condition abstract_relation(const Subject& subject, const Object& object, const char* file = __builtin_FILE(),
                                      unsigned line = __builtin_LINE()) {
  return {make_condition(condition_kind::abstract_relation, subject.ezs_index, object.ezs_index, &names_of<Property>,
                         nullptr, false, &diagnostic::on_condition_v<Property, class_of_t<Subject>, class_of_t<Object>>,
                         {file, line})};
}

/// The skill creates the element (SkiROS2's ConditionGenerate): as a post-condition, the parameter is bound,
/// when the skill succeeds, to an element of the world model that the skill added (a primitive calls
/// `PrimitiveContext::create`). Holds when the parameter is bound to an element of the world model. Only an
/// EZS_OPTIONAL parameter can be generated: a required or inferred one is an element that exists before the
/// skill starts (docs/troubleshooting.md#generate-not-optional).
template <class Subject>
requires ontology_class<class_of_t<Subject>>
constexpr condition generate(const Subject& subject, const char* file = __builtin_FILE(),
                             unsigned line = __builtin_LINE()) {
  return {
      make_condition(condition_kind::generate, subject.ezs_index, -1, nullptr, nullptr, false, nullptr, {file, line})};
}

}  // namespace ezs
