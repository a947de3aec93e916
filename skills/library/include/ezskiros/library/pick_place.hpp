// pick and place: compound skills over the primitives, with the parameters and conditions of the EzSkiROS
// paper's listing (typed by the project ontology: an arm is part of a robot through cora:robotPart, a gripper
// of an arm through sumo:part).
#pragma once

#include <ezskiros/library/primitives.hpp>

namespace ezs::library {

struct Pick : ezs::Skill<Pick> {
  static constexpr std::string_view name = "pick";
  EZS_INFERRED(cora::Robot, Robot);
  EZS_INFERRED(rparts::ArmDevice, Arm);
  EZS_INFERRED(skiros::TransformationPose, StartPose);
  EZS_INFERRED(skiros::GraspingPose, GraspPose);
  EZS_INFERRED(skiros::ApproachPose, ApproachPose);
  EZS_INFERRED(skiros::Workstation, Workstation);
  EZS_INFERRED(skiros::Location, ObjectLocation);
  EZS_REQUIRED(skiros::Product, Object);
  EZS_REQUIRED(rparts::GripperEffector, Gripper);

  constexpr void description() {
    pre += Gripper.part(Arm);
    pre += Arm.robotPart(Robot);
    pre += Arm.at(StartPose);
    pre += Robot.at(Workstation);
    pre += Workstation.contain(ObjectLocation);
    pre += ObjectLocation.contain(Object);
    pre += Object.hasA(GraspPose);
    pre += Object.hasA(ApproachPose);
    pre += Gripper.ContainerState() == "Empty";
    hold += Robot.at(Workstation);
    post += Gripper.contain(Object);
    post += ~ObjectLocation.contain(Object);
  }

  constexpr auto expand() const {
    return ezs::sequence_star(
        ezs::child<GripperOpen>(),                                //
        ezs::child<MoveArm>(ezs::remap<"Target">(ApproachPose)),  //
        ezs::child<MoveArm>(ezs::remap<"Target">(GraspPose)),     //
        ezs::child<GripperClose>(),                               //
        ezs::child<MoveArm>(ezs::remap<"Target">(ApproachPose)),  //
        ezs::child<WmMoveObject>(ezs::remap<"StartLocation">(ObjectLocation), ezs::remap<"TargetLocation">(Gripper)));
  }
};

struct Place : ezs::Skill<Place> {
  static constexpr std::string_view name = "place";
  EZS_INFERRED(cora::Robot, Robot);
  EZS_INFERRED(rparts::ArmDevice, Arm);
  EZS_INFERRED(skiros::PlacingPose, PlacingPose);
  EZS_INFERRED(skiros::ApproachPose, ApproachPose);
  EZS_REQUIRED(skiros::Location, PlacingLocation);
  EZS_REQUIRED(skiros::Product, Object);
  EZS_REQUIRED(rparts::GripperEffector, Gripper);

  constexpr void description() {
    pre += Gripper.part(Arm);
    pre += Arm.robotPart(Robot);
    pre += PlacingLocation.hasA(PlacingPose);
    pre += PlacingLocation.hasA(ApproachPose);
    pre += Gripper.contain(Object);
    hold += Gripper.contain(Object);
    post += PlacingLocation.contain(Object);
    post += ~Gripper.contain(Object);
  }

  constexpr auto expand() const {
    return ezs::sequence_star(
        ezs::child<MoveArm>(ezs::remap<"Target">(ApproachPose)),  //
        ezs::child<MoveArm>(ezs::remap<"Target">(PlacingPose)),   //
        ezs::child<GripperOpen>(),                                //
        ezs::child<MoveArm>(ezs::remap<"Target">(ApproachPose)),  //
        ezs::child<WmMoveObject>(ezs::remap<"StartLocation">(Gripper), ezs::remap<"TargetLocation">(PlacingLocation)));
  }
};

/// pick then place, as the demo task runs it.
struct PickAndPlace : ezs::Skill<PickAndPlace> {
  static constexpr std::string_view name = "pick_and_place";
  EZS_REQUIRED(skiros::Product, Object);
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Location, Target);
  constexpr void description() { post += Target.contain(Object); }
  constexpr auto expand() const {
    return ezs::sequence_star(ezs::child<Pick>(), ezs::child<Place>(ezs::remap<"PlacingLocation">(Target)));
  }
};

}  // namespace ezs::library
