// What description() says about a parameter besides its conditions. SkiROS2's ParamOptions (Lock, Consume,
// Unspecify): `ezs::lock(Camera);` adds the conditions SkiROS2's addParam adds for it, and marks the parameter so
// that the skill manager does what SkiROS2's does (docs/skiros2-idioms.md#paramoptions). And what SkiROS2's
// modifyDescription does to a base description's parameter: `ezs::make_inferred(Object);` in an extending skill.
#pragma once

#include <ezskiros/dsl/conditions.hpp>
#include <ezskiros/dsl/param.hpp>

namespace ezs {

namespace detail {
/// skiros:StateProperty, which SkiROS2's Lock names by its CURIE whatever the ontology (skiros.owl declares it).
inline constexpr entity_names state_property{"skiros:StateProperty",
                                             "http://rvmi.aau.dk/ontologies/skiros.owl#StateProperty"};

/// The values of skiros:StateProperty a lock tests for and writes (SkiROS2's Lock tests for "Idle").
inline constexpr const char* state_idle = "Idle";
inline constexpr const char* state_busy = "Busy";

/// A condition an option adds: marked, so that the warnings about written conditions leave it alone.
constexpr condition from_option(condition c) {
  c.ezs_record.from_option = true;
  return c;
}
/// `P.StateProperty() op "Idle"`, written without the generated property type (the DSL does not include it).
constexpr condition state_is(int subject, compare_op op, source_line at) {
  literal_value idle{};
  idle.kind = value_kind::string;
  idle.text = state_idle;
  return from_option({make_data_condition(subject, &state_property, false, nullptr, op, idle, at)});
}

/// What the options take: a parameter of the skill whose description() is running.
template <class P>
concept skill_parameter = requires(const P& p) {
  p.ezs_owner;
  p.ezs_index;
};
}  // namespace detail

/// ParamOptions.Lock: the element is a device only one skill may use at a time. Pre- and post-condition
/// `P.StateProperty() == "Idle"`, hold-condition `!= "Idle"`; the skill manager sets it "Busy" once the
/// pre-conditions hold and "Idle" again when the skill ends (success, failure or preemption), so a second skill
/// locking the same element cannot start meanwhile.
template <class P>
requires ontology_class<class_of_t<P>>
constexpr void lock(const P& p, const char* file = __builtin_FILE(), unsigned line = __builtin_LINE()) {
  skill_base& s = *p.ezs_owner;
  s.pre += detail::state_is(p.ezs_index, compare_op::eq, {file, line});
  s.hold += detail::state_is(p.ezs_index, compare_op::ne, {file, line});
  s.post += detail::state_is(p.ezs_index, compare_op::eq, {file, line});
  s.ezs_set_option(p.ezs_index, option_lock);
}

/// ParamOptions.Consume: the skill removes the element from the world model (post-condition
/// `~ezs::generate(P)`: after success the parameter names no element).
template <class P>
requires ontology_class<class_of_t<P>>
constexpr void consume(const P& p, const char* file = __builtin_FILE(), unsigned line = __builtin_LINE()) {
  p.ezs_owner->post += detail::from_option(~generate(p, file, line));
  p.ezs_owner->ezs_set_option(p.ezs_index, option_consume);
}

/// ParamOptions.Unspecify: after success the parameter is unset (post-condition `~ezs::is_specified(P)`); the
/// skill manager clears it, so later siblings do not receive its value.
template <detail::skill_parameter P>
constexpr void unspecify(const P& p, const char* file = __builtin_FILE(), unsigned line = __builtin_LINE()) {
  p.ezs_owner->post += detail::from_option(~is_specified(p, file, line));
  p.ezs_owner->ezs_set_option(p.ezs_index, option_unspecify);
}

/// In a skill that extends another (derives from it), after the base's description(): the base's parameter
/// becomes required, optional or inferred (SkiROS2's modifyDescription changing a parameter's ParamTypes). The
/// rules then hold the parameter to its new kind: an inferred one must be linked, a required one provided.
template <detail::skill_parameter P>
constexpr void make_required(const P& p) {
  p.ezs_owner->ezs_set_kind(p.ezs_index, param_kind::required);
}
template <detail::skill_parameter P>
constexpr void make_optional(const P& p) {
  p.ezs_owner->ezs_set_kind(p.ezs_index, param_kind::optional);
}
template <detail::skill_parameter P>
constexpr void make_inferred(const P& p) {
  p.ezs_owner->ezs_set_kind(p.ezs_index, param_kind::inferred);
}

}  // namespace ezs
