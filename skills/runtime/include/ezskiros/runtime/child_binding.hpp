// Where a child skill's parameters get their values from, before it grounds its inferred ones: its bindings in
// the tree (a remap reads the parent's parameter, a specify is the value written), else the parent's parameter
// of the same name, else what an earlier sibling grounded under that name. One function, for the skill node that
// starts the child (skill_node.cpp) and for the launch check that follows the task's state (task_state_checks.cpp).
#pragma once

#include <cstddef>
#include <map>
#include <string>

#include <ezskiros/dsl/tree.hpp>

#include "ezskiros/runtime/condition_eval.hpp"
#include "ezskiros/runtime/world_model.hpp"

namespace ezs::runtime {

/// The parent a child takes its values from: its parameters and their values ("" for none yet).
struct ParentValues {
  const param_record* params = nullptr;
  std::size_t param_count = 0;
  const Binding* values = nullptr;
  /// What earlier siblings grounded, by name; null where it is not known (at launch).
  const std::map<std::string, std::string>* shared = nullptr;
};

/// The values of `skill`'s parameters ("" for none: an inferred parameter is grounded later) when the node with
/// `bindings` starts under `parent`. Element ids of specifies are expanded with `world`'s prefixes.
Binding bind_from_parent(const skill_info& skill, const binding_record* bindings, int binding_count,
                         const ParentValues& parent, const WorldModel& world);

}  // namespace ezs::runtime
