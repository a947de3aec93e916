// A port of skiros2_examples' planning example: the descriptions Locate, Drive, Pick, Place and the compound
// skills locate_fake, drive_fake, pick_fake, place_fake that run them on the world model alone. Upstream:
// RobotLabLTH/skiros2_examples, src/skiros2_examples/planning_example/planning_skills.py. Each compound skill
// extends its description (SkiROS2's setDescription(Drive(), ...)): the type derives from it and adds a tree.
#pragma once

#include "std_lib_utility_primitives.hpp"

namespace port::planning_example {

using port::std_lib::Wait;
using port::std_lib::WmMoveObject;
using port::std_lib::WmSetRelation;

/// Locate: the camera is locked (ParamOptions.Lock); the robot is SkiROS2's implicit Robot.
struct Locate : ezs::Skill<Locate> {
  static constexpr std::string_view name = "locate";
  EZS_ROBOT(sumo::Agent, Robot);
  EZS_REQUIRED(skiros::Location, Container);
  EZS_OPTIONAL(skiros::Product, Object);
  EZS_REQUIRED(skiros::DepthCamera, Camera);
  constexpr void description() {
    ezs::lock(Camera);
    pre += Robot.at(Container);
    pre += ezs::abstract_relation<skiros::partReference>(Container, Object);
    post += Container.contain(Object);
    post += ezs::has_property<skiros::Position>(Object);
  }
};

struct Drive : ezs::Skill<Drive> {
  static constexpr std::string_view name = "drive";
  EZS_ROBOT(sumo::Agent, Robot);
  EZS_INFERRED(skiros::Location, StartLocation);
  EZS_REQUIRED(skiros::Location, TargetLocation);
  constexpr void description() {
    pre += Robot.at(StartLocation);
    post += ~Robot.at(StartLocation);
    post += Robot.at(TargetLocation);
  }
};

/// Pick. Upstream infers the gripper from nothing but its ContainerState: any empty gripper of any robot would
/// do, and the DSL rejects that (unlinked-inferred). The port links it to the arm it is given, as
/// skiros2_std_lib's ManipulatorDescription does (skiros:hasA Arm Gripper).
struct Pick : ezs::Skill<Pick> {
  static constexpr std::string_view name = "pick";
  EZS_ROBOT(sumo::Agent, Robot);
  EZS_INFERRED(skiros::Location, Container);
  EZS_REQUIRED(skiros::Product, Object);
  EZS_REQUIRED(rparts::ArmDevice, Arm);
  EZS_INFERRED(rparts::GripperEffector, Gripper);
  constexpr void description() {
    pre += Arm.hasA(Gripper);  // not upstream: see above
    pre += Gripper.ContainerState() == "Empty";
    pre += Container.contain(Object);
    hold += Robot.at(Container);
    post += ~(Gripper.ContainerState() == "Empty");
    post += Gripper.contain(Object);
  }
};

/// Place. As for Pick, upstream's Gripper and Object are linked to each other but to no given parameter; the
/// port links the gripper to the arm.
struct Place : ezs::Skill<Place> {
  static constexpr std::string_view name = "place";
  EZS_ROBOT(sumo::Agent, Robot);
  EZS_REQUIRED(skiros::Location, PlacingLocation);
  EZS_REQUIRED(rparts::ArmDevice, Arm);
  EZS_INFERRED(rparts::GripperEffector, Gripper);
  EZS_INFERRED(skiros::Product, Object);
  constexpr void description() {
    pre += Arm.hasA(Gripper);  // not upstream: see above
    pre += Gripper.contain(Object);
    hold += Robot.at(PlacingLocation);
    post += Gripper.ContainerState() == "Empty";
    post += ~Gripper.contain(Object);
    post += PlacingLocation.contain(Object);
  }
};

/// locate_fake: waits a second.
struct LocateFake : Locate {
  static constexpr std::string_view name = "locate_fake";
  constexpr auto expand() const { return ezs::sequence(ezs::child<Wait>(ezs::specify<"Duration">(1.0))); }
};

/// drive_fake: waits, then moves the robot in the world model (upstream's set_at helper: Src is the robot,
/// Dst the location, Relation skiros:at).
struct DriveFake : Drive {
  static constexpr std::string_view name = "drive_fake";
  constexpr auto expand() const {
    return ezs::sequence(
        ezs::child<Wait>(ezs::specify<"Duration">(1.0)),
        ezs::child<WmSetRelation>(ezs::remap<"Dst">(StartLocation), ezs::specify<"Src">(Robot),
                                  ezs::specify<"Relation">(skiros::at{}), ezs::specify<"RelationState">(false)),
        ezs::child<WmSetRelation>(ezs::remap<"Dst">(TargetLocation), ezs::specify<"Src">(Robot),
                                  ezs::specify<"Relation">(skiros::at{}), ezs::specify<"RelationState">(true)));
  }
};

/// pick_fake: waits, then moves the object from its container into the gripper.
struct PickFake : Pick {
  static constexpr std::string_view name = "pick_fake";
  constexpr auto expand() const {
    return ezs::sequence(
        ezs::child<Wait>(ezs::specify<"Duration">(1.0)),
        ezs::child<WmMoveObject>(ezs::remap<"StartLocation">(Container), ezs::remap<"TargetLocation">(Gripper)));
  }
};

/// place_fake: waits, then moves the object from the gripper to the placing location.
struct PlaceFake : Place {
  static constexpr std::string_view name = "place_fake";
  constexpr auto expand() const {
    return ezs::sequence(
        ezs::child<Wait>(ezs::specify<"Duration">(1.0)),
        ezs::child<WmMoveObject>(ezs::remap<"StartLocation">(Gripper), ezs::remap<"TargetLocation">(PlacingLocation)));
  }
};

}  // namespace port::planning_example
