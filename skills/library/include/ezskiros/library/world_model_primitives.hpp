// The library's world-model utilities (wm_move_object, wm_set_relation, wm_set_properties, wm_add_element): they
// change the world model in one step and need no simulation, so programs and tests without one can run them.
#pragma once

#include <map>
#include <string>

#include "ezskiros/runtime/primitive.hpp"

namespace ezs::library {

/// The implementations of the world-model utilities, by skill name, for the executor.
std::map<std::string, runtime::PrimitiveFactory> world_model_primitives();

}  // namespace ezs::library
