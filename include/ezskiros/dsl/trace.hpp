// The trace of a skill at launch: its one record (skill_info.hpp), produced by running the same constexpr
// description() the compiler checks. The launch checker and the skill manager read it.
#pragma once

#include <ezskiros/dsl/check.hpp>
#include <ezskiros/dsl/skill_info.hpp>

namespace ezs {

/// The record of skill type S: the same constant the compile-time tree checks read for a child.
template <skill_description S>
constexpr const skill_info& trace_of() {
  return skill_info_v<S>;
}

}  // namespace ezs
