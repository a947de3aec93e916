// Conditions of a description evaluated against the world model, with parameters bound to elements: what
// grounding filters by, and what the skill manager checks before, during and after a skill.
#pragma once

#include <string>
#include <vector>

#include <ezskiros/dsl/condition_text.hpp>
#include <ezskiros/dsl/records.hpp>

#include "ezskiros/runtime/world_model.hpp"

namespace ezs::runtime {

/// Element IRIs by parameter index ("" for unbound); term and literal parameters hold their value text.
using Binding = std::vector<std::string>;

enum class Truth { yes, no, unknown };  // unknown: a parameter it needs is unbound

/// Evaluates `set[i]` (an any_of evaluates its alternatives, which follow it).
Truth evaluate(const WorldModel& world, const condition_record* set, std::size_t i, const Binding& binding);

/// The index of the first of the `size` conditions of `set` that does not hold (an any_of and its alternatives
/// count as one), or -1.
int first_false(const WorldModel& world, const condition_record* set, std::size_t size, const Binding& binding);

/// Parses a literal for comparison: a number, a boolean or a string, as the condition's value says.
bool compare_literal(const Literal& have, compare_op op, const literal_value& want);

}  // namespace ezs::runtime
