// The primitive skills of the library: descriptions only (header-only, checked at compile time). Their
// implementations, which drive the planner and the simulation, are registered by the skill manager.
#pragma once

#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

namespace ezs::library {

/// Moves the arm's tool frame to a pose (planned around obstacles).
struct MoveArm : ezs::Skill<MoveArm> {
  static constexpr std::string_view name = "move_arm";
  EZS_REQUIRED(rparts::ArmDevice, Arm);
  EZS_REQUIRED(skiros::TransformationPose, Target);
  constexpr void description() { post += Arm.at(Target); }
};

/// Opens the gripper; it then holds nothing.
struct GripperOpen : ezs::Skill<GripperOpen> {
  static constexpr std::string_view name = "gripper_open";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  constexpr void description() { post += Gripper.ContainerState() == "Empty"; }
};

/// Closes the gripper on an object between its fingers.
struct GripperClose : ezs::Skill<GripperClose> {
  static constexpr std::string_view name = "gripper_close";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {
    pre += Gripper.ContainerState() == "Empty";
    post += Gripper.ContainerState() == "Full";
  }
};

/// Adds an element of class `Type` inside `Container` and binds `Element` to it: SkiROS2's ConditionGenerate
/// (the element the post-condition asks for is created by the skill). `Type` must be a subclass of `Element`'s
/// class; an `Element` the caller already bound is refused.
struct WmAddElement : ezs::Skill<WmAddElement> {
  static constexpr std::string_view name = "wm_add_element";
  EZS_REQUIRED(skiros::Location, Container);
  EZS_REQUIRED(ezs::class_term, Type);
  EZS_OPTIONAL(skiros::Manipulatable, Element);
  constexpr void description() {
    post += ezs::generate(Element);
    post += Container.contain(Element);
  }
};

/// SkiROS2's wm_set_relation: sets (or, with RelationState false, removes) Src Relation Dst in the world model.
struct WmSetRelation : ezs::Skill<WmSetRelation> {
  static constexpr std::string_view name = "wm_set_relation";
  EZS_REQUIRED(sumo::Object, Src);
  EZS_REQUIRED(ezs::property_term, Relation);
  EZS_REQUIRED(sumo::Object, Dst);
  EZS_OPTIONAL(ezs::xsd::boolean, RelationState);
  constexpr void description() { Relation.relates(Src, Dst); }  // Src Relation Dst: in its domain and range
};

/// SkiROS2's wm_set_properties: sets a data property of an element.
struct WmSetProperties : ezs::Skill<WmSetProperties> {
  static constexpr std::string_view name = "wm_set_properties";
  EZS_REQUIRED(sumo::Object, Src);
  EZS_REQUIRED(ezs::property_term, Property);
  EZS_REQUIRED(ezs::xsd::literal, Value);
  constexpr void description() { Property.relates(Src, Value); }  // Value of the property's datatype
};

/// SkiROS2's wm_move_object: Object leaves StartLocation and is contained by TargetLocation (a location or a
/// gripper: anything that can contain, so the parameters are sumo:Object).
struct WmMoveObject : ezs::Skill<WmMoveObject> {
  static constexpr std::string_view name = "wm_move_object";
  EZS_REQUIRED(sumo::Object, StartLocation);
  EZS_REQUIRED(sumo::Object, TargetLocation);
  EZS_REQUIRED(skiros::Manipulatable, Object);
  constexpr void description() {}
};

}  // namespace ezs::library
