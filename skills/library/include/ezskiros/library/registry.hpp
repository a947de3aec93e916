// The skill library as the `ezskiros` command knows it.
#pragma once

#include <ezskiros/library/pick_place.hpp>

#include "ezskiros/runtime/skill_registry.hpp"

namespace ezs::library {

inline runtime::SkillRegistry registry() {
  return runtime::make_registry<MoveArm, GripperOpen, GripperClose, WmSetRelation, WmSetProperties, WmMoveObject, Pick,
                                Place, PickAndPlace>();
}

}  // namespace ezs::library
