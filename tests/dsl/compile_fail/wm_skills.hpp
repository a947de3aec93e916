// Child skills the compound-skill compile-fail tests share (as SkiROS2's world-model utilities).
#pragma once

#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct WmMoveObject : ezs::Skill<WmMoveObject> {
  static constexpr std::string_view name = "wm_move_object";
  EZS_REQUIRED(skiros::Location, StartLocation);
  EZS_REQUIRED(skiros::Location, TargetLocation);
  EZS_REQUIRED(skiros::Manipulatable, Object);
  constexpr void description() {
    pre += StartLocation.contain(Object);
    post += TargetLocation.contain(Object);
    post += ~StartLocation.contain(Object);
  }
};

struct WmSetRelation : ezs::Skill<WmSetRelation> {
  static constexpr std::string_view name = "wm_set_relation";
  EZS_REQUIRED(skiros::Location, Src);
  EZS_REQUIRED(ezs::property_term, Relation);
  EZS_REQUIRED(skiros::Location, Dst);
  EZS_OPTIONAL(ezs::xsd::boolean, RelationState);
  constexpr void description() {}
};

struct Release : ezs::Skill<Release> {
  static constexpr std::string_view name = "release";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {
    pre += Gripper.contain(Object);
    post += ~Gripper.contain(Object);
  }
};

struct Lift : ezs::Skill<Lift> {
  static constexpr std::string_view name = "lift";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() { pre += Gripper.contain(Object); }
};
