// Which robot the simulation drives: the command line's --robot/--tip/--package-path, else what the scene's robot
// element names (docs/commands.md#the-robot), else the demo's own arm.
#pragma once

#include <string>
#include <vector>

#include "ezskiros/runtime/world_model.hpp"

namespace ezs::library {

/// The robot the simulation drives: a URDF (empty: the demo's own arm, demo_arm_urdf()), its tool centre point
/// link (empty: the tip of its longest serial chain) and where its package:// meshes are (then ROS_PACKAGE_PATH);
/// its collision meshes as triangle meshes, or as their convex hulls (docs/sim-planner.md#the-arm); its SRDF, whose
/// collision rules say which of its links touch by design (empty: none).
struct RobotOptions {
  std::string urdf;
  std::string tip;
  std::vector<std::string> package_paths;
  bool convex_hulls = false;
  std::string srdf;
};

/// Where package:// URIs are looked for: the given directories, then ROS_PACKAGE_PATH's.
std::vector<std::string> package_search_path(const RobotOptions& robot);

/// The scene element `run` drives: the scene's first arm device.
inline constexpr const char* kArmDevice = "http://www.inf.ufrgs.br/phi-group/ontologies/RParts.owl#ArmDevice";
inline constexpr const char* kRobotDescription = "http://rvmi.aau.dk/ontologies/skiros.owl#RobotDescription";
inline constexpr const char* kTipLink = "http://rvmi.aau.dk/ontologies/skiros.owl#TipLink";

/// `given`, completed from the scene: where it names no URDF, the `skiros:RobotDescription` of the scene's arm
/// device, or of the robot that arm is a part of (`cora:robotPart`), with its `skiros:TipLink`. The URDF's path
/// is relative to the scene file's directory, or a file:// or package:// URI (on given.package_paths, then
/// ROS_PACKAGE_PATH). Throws std::runtime_error naming the scene file and the value's line when that file is
/// not there. The command line wins: a URDF given there takes nothing from the scene.
RobotOptions with_scene_robot(RobotOptions given, const runtime::WorldModel& scene, const std::string& scene_file);

}  // namespace ezs::library
