// What `run` checks of the scene against the arm it drives and the simulation it builds, before anything moves
// (docs/launch-checks.md#the-arms-reach). `check` knows neither; these findings join the launch report of `run` and
// `demo`.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <ezskiros/planner/arm_model.hpp>
#include <ezskiros/sim/scene_spec.hpp>

#include "ezskiros/runtime/launch_checker.hpp"
#include "ezskiros/runtime/report.hpp"
#include "ezskiros/runtime/world_model.hpp"

namespace ezs::library {

/// Every skiros:TransformationPose of the scene that does not move with an object (no skiros:Manipulatable on
/// its frame chain) and lies farther from the arm's base than the arm reaches: a motion to it cannot be planned
/// (out-of-reach, a warning: the task may not move there). Every other pose where the gripper, with the tool
/// centre point there and its fingers open, touches the scene's fixed parts, or the object the pose moves with
/// (pose-in-collision, a warning; sim::ToolClearance): the message says whether closed it touches too. Every pose
/// where the tool is clear, the joint values the planner would try for it (planner::GoalConfigurations, from
/// `start` and `seed`): none within the joints' limits is out-of-reach, every one with the arm in the scene's
/// fixed parts pose-in-collision (warnings). `objects` are the scene's shapes (scene_from_world(scene):
/// run_session converts them once, for these checks and the simulation); `start` where the arm starts
/// (start_configuration).
void check_reach(const runtime::WorldModel& scene, const sim::SceneSpec& objects, const std::string& scene_file,
                 const planner::ArmModel& arm, const planner::Joints& start, std::uint64_t seed,
                 runtime::Report& report);

/// The poses a skill of the task carries an object to, judged with the object in the gripper, as the planner will
/// meet them: a skill whose hold condition keeps an object in the gripper (G.skiros:contain(O), both known at launch:
/// the library's place) grounded on the scene (its PlacingPose, its ApproachPose), and each MoveArm of its tree to
/// one of its parameters. The object is held as the pick grasps it, at its first skiros:GraspingPose, and checked
/// with the arm at the goal configurations the planner tries (planner::GoalConfigurations), against the scene's fixed
/// parts: every one in them is pose-in-collision (a warning, at the pose's line; the message names the skill and
/// its task line). A pose check_reach warned of already, or that moves with an object, is not judged again.
/// `launch`: the checked launch, for its trees and the skills its task starts (CheckedLaunch::started).
void check_carried_objects(const runtime::WorldModel& scene, const sim::SceneSpec& objects,
                           const std::string& scene_file, const planner::ArmModel& arm, const planner::Joints& start,
                           std::uint64_t seed, const runtime::CheckedLaunch& launch, runtime::Report& report);

/// The arm at its start configuration `q0` (start_configuration, the fingers open as the simulation starts), checked as
/// the planner checks it: touching the scene, or two of its own links touching (neither adjacent nor a pair its
/// SRDF disables), no motion can be planned from there (start-in-collision, an error at the arm device's line;
/// for two links the message writes the SRDF rule that would allow them).
void check_start(const runtime::WorldModel& scene, const sim::SceneSpec& objects, const std::string& scene_file,
                 const planner::ArmModel& arm, const runtime::Element& arm_device, const planner::Joints& q0,
                 runtime::Report& report);

/// Every pair of the scene's shapes, one of them an object a skill can move (skiros:Manipulatable), that overlap
/// deeper than kOverlapTolerance as the scene places them: the simulation pushes them apart as it starts (overlap,
/// a warning, at the movable one's line; at most kOverlapsReported of them, and a note of how many more).
void check_overlaps(const runtime::WorldModel& scene, const sim::SceneSpec& objects, const std::string& scene_file,
                    runtime::Report& report);
/// What `run` checks of the scene against its arm and simulation, each check above once: the arm's start
/// configuration (start_configuration of the scene's first arm device, the arm's home without one) found once for
/// check_reach, check_carried_objects and check_start, and returned: the simulation starts the arm where it was
/// judged. `seed` is the run's; `launch`, where given, the checked launch of the task (check_carried_objects).
planner::Joints check_arm_and_scene(const runtime::WorldModel& scene, const sim::SceneSpec& objects,
                                    const std::string& scene_file, const planner::ArmModel& arm, std::uint64_t seed,
                                    runtime::Report& report, const runtime::CheckedLaunch* launch = nullptr);

inline constexpr double kOverlapTolerance = 0.005;  // m: a cup set down a few millimetres into its table is fine
inline constexpr std::size_t kOverlapsReported = 100;

}  // namespace ezs::library
