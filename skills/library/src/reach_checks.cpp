#include "ezskiros/library/reach_checks.hpp"

#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <utility>

#include <ezskiros/library/primitives.hpp>

#include <ezskiros/planner/goal_configurations.hpp>
#include <ezskiros/sim/scene_overlaps.hpp>
#include <ezskiros/sim/tool_clearance.hpp>

#include "ezskiros/library/robot_options.hpp"
#include "ezskiros/library/sim_environment.hpp"
#include "ezskiros/ontology/limits.hpp"
#include "ezskiros/runtime/child_binding.hpp"
#include "ezskiros/runtime/frames.hpp"
#include "ezskiros/runtime/grounding.hpp"
#include "ezskiros/runtime/literals.hpp"
#include "ezskiros/sim/ode_collision_checker.hpp"

namespace ezs::library {

namespace {
const std::string S = "http://rvmi.aau.dk/ontologies/skiros.owl#";

/// The object a skill can move that `e` is given in the frame of (`e` itself, or the nearest one up its frame
/// chain): a pose in its frame moves with it. Null if none.
const runtime::Element* carrying_object(const runtime::WorldModel& w, const runtime::FrameIndex& frames,
                                        const runtime::Element& e) {
  const runtime::Element* at = &e;
  for (int depth = 0; at != nullptr && depth < runtime::FrameIndex::max_depth; ++depth) {
    if (w.is_a(*at, S + "Manipulatable")) return at;
    at = frames.parent(w, *at);
  }
  return nullptr;
}

std::string named(const runtime::WorldModel& w, const runtime::Element& e) {
  return w.curie(e.id) + (e.label.empty() ? "" : " (" + e.label + ")");
}

/// With the tool clear at `target`, the joint values the planner would try to put it there (GoalConfigurations,
/// from where the arm starts): none within the joints' limits is out-of-reach, all with the arm in the scene's
/// fixed parts pose-in-collision.
void check_goals(const runtime::WorldModel& scene, const runtime::Element& pose, const Eigen::Isometry3d& target,
                 const std::string& scene_file, const planner::ArmModel& arm,
                 const sim::OdeCollisionChecker& fixed_parts, const planner::Joints& start, std::uint64_t seed,
                 runtime::Report& report) {
  planner::GoalConfigurations goals(arm, fixed_parts, target, start, seed);
  if (goals.next()) return;
  if (!goals.ik_failure().empty())
    report.warning("out-of-reach", scene_file, pose.line,
                   named(scene, pose) + ": the arm cannot put its tool centre point there (inverse kinematics: " +
                       goals.ik_failure() + "): a motion to it cannot be planned");
  else
    report.warning("pose-in-collision", scene_file, pose.line,
                   named(scene, pose) + ": with the tool centre point there, the arm is in the scene's fixed parts " +
                       "at each of the " + std::to_string(planner::GoalConfigurations::kTries) +
                       " joint configurations the planner tries (the last: " + goals.last_contact() +
                       "): a motion to it cannot be planned");
}

/// `checker` with what a skill can move taken out: the scene's fixed parts (the moved may have moved away by then).
void fixed_parts_only(sim::OdeCollisionChecker& checker, const sim::SceneSpec& objects) {
  for (const auto& o : objects.objects)
    if (o.mass > 0) checker.update_object(o.id, o.shape.origin, false);
}

/// What skill `started` holds in the gripper while it runs: the object of each hold condition
/// G.skiros:contain(O) whose two values the launch knows, G a gripper (rparts:GripperEffector: a box that contains
/// the object while a skill runs does not put it in the gripper) and O an object with a shape (the scene's object
/// index `objects`).
std::vector<std::size_t> held_by(const runtime::WorldModel& scene, const runtime::StartedSkill& started,
                                 const std::map<std::string, std::size_t>& objects) {
  std::vector<std::size_t> held;
  const skill_info& s = *started.skill;
  for (std::size_t i = 0; i < s.set_sizes[1]; ++i) {
    const condition_record& c = s.sets[1][i];
    if (c.kind != condition_kind::relation || !c.positive || c.subject < 0 || c.object < 0 || c.property == nullptr ||
        c.property->iri != S + "contain")
      continue;
    const runtime::Element* gripper = scene.find(started.known[static_cast<std::size_t>(c.subject)]);
    const auto it = objects.find(started.known[static_cast<std::size_t>(c.object)]);
    if (gripper != nullptr && scene.is_a(*gripper, std::string(ezs::iri_v<rparts::GripperEffector>)) &&
        it != objects.end())
      held.push_back(it->second);
  }
  return held;
}

/// The object's pose in the tool frame once the gripper holds it: as the pick grasps it, at the first of its
/// skiros:GraspingPose elements (skiros:hasA, in id order, as grounding tries them). Nothing without one.
std::optional<Eigen::Isometry3d> held_in_tcp(const runtime::WorldModel& scene, const runtime::FrameIndex& frames,
                                             const sim::ObjectSpec& object, std::string& grasp) {
  for (const std::string& g : scene.objects(object.id, S + "hasA")) {
    const runtime::Element* e = scene.find(g);
    if (e == nullptr || !scene.is_a(*e, S + "GraspingPose")) continue;
    const Eigen::Isometry3d at = element_pose(scene, frames, g);
    if (!at.matrix().allFinite()) return std::nullopt;
    grasp = g;
    return at.inverse() * object.shape.origin;
  }
  return std::nullopt;
}
}  // namespace

void check_carried_objects(const runtime::WorldModel& scene, const sim::SceneSpec& objects,
                           const std::string& scene_file, const planner::ArmModel& arm, const planner::Joints& start,
                           std::uint64_t seed, const runtime::CheckedLaunch& launch, runtime::Report& report) {
  if (!launch.trees.task) return;
  const runtime::FrameIndex frames(scene);
  std::map<std::string, std::size_t> object_index;
  for (std::size_t i = 0; i < objects.objects.size(); ++i)
    if (objects.objects[i].mass > 0) object_index.emplace(objects.objects[i].id, i);
  // The scene's fixed parts, as check_reach judges the empty gripper, and the held object travelling with the tool;
  // the fingers closed on it (what the fingers themselves touch there, open or closed, check_reach said). Built for
  // the first pose to judge: most tasks carry nothing.
  std::optional<sim::OdeCollisionChecker> fixed_parts;
  const skill_info& move_arm = ezs::skill_info_v<MoveArm>;
  const int target_param = 1;  // MoveArm's Target
  static_assert(MoveArm().Target.ezs_index == target_param);
  // The poses check_reach warned of are not judged again, and each (object, pose) once, for the first skill that
  // carries it there (the launch keeps each skill on the same values once: a task of many places of one cup is one).
  std::set<int> warned;
  for (const runtime::Problem& p : report.problems)
    if (p.file == scene_file && (p.code == "out-of-reach" || p.code == "pose-in-collision")) warned.insert(p.line);
  std::set<std::pair<std::size_t, std::string>> judged;
  for (const runtime::StartedSkill& started : launch.started.skills) {
    const std::vector<std::size_t> held = held_by(scene, started, object_index);
    const any_tree* tree = held.empty() ? nullptr : launch.trees.tree_of(started.skill);
    if (tree == nullptr) continue;
    // Its inferred parameters as the skill will ground them (place's PlacingPose: the place location's).
    const runtime::GroundingResult grounded = runtime::ground(*started.skill, scene, started.known, false);
    if (!grounded.ok) continue;  // no-grounding's
    const runtime::ParentValues parent{started.skill->params, started.skill->param_count, &grounded.binding, nullptr};
    for (const node_record& n : tree->nodes) {
      if (n.kind != node_kind::skill || n.skill != &move_arm) continue;
      const binding_record* b =
          n.binding_count > 0 ? &tree->bindings[static_cast<std::size_t>(n.first_binding)] : nullptr;
      const std::string target = runtime::bind_from_parent(move_arm, b, n.binding_count, parent, scene)[target_param];
      const runtime::Element* pose = scene.find(target);
      // A pose that moves with an object is where that object will be.
      if (pose == nullptr || carrying_object(scene, frames, *pose) != nullptr || warned.count(pose->line) != 0)
        continue;
      for (const std::size_t o : held) {
        if (!judged.emplace(o, target).second) continue;
        const sim::ObjectSpec& object = objects.objects[o];
        std::string grasp;
        const std::optional<Eigen::Isometry3d> in_tcp = held_in_tcp(scene, frames, object, grasp);
        const Eigen::Isometry3d at = element_pose(scene, frames, target);
        if (!in_tcp || !at.matrix().allFinite()) continue;
        if (!fixed_parts) {
          fixed_parts.emplace(arm, objects);
          fixed_parts_only(*fixed_parts, objects);
          fixed_parts->set_finger_opening(0);
        }
        fixed_parts->update_object(object.id, object.shape.origin, true);
        fixed_parts->hold(object.id, *in_tcp);
        planner::GoalConfigurations goals(arm, *fixed_parts, at, start, seed);
        // Inverse kinematics does not depend on what the gripper holds: a pose out of reach check_reach reported.
        if (!goals.next() && goals.ik_failure().empty())
          report.warning("pose-in-collision", scene_file, pose->line,
                         named(scene, *pose) + ": with the tool centre point there and " +
                             named(scene, *scene.find(object.id)) + " in the gripper, held as at " +
                             scene.curie(grasp) + " (" + started.who + " at " + launch.trees.task->file + ":" +
                             std::to_string(started.line) + " carries it there), the arm or what it holds is in the " +
                             "scene's fixed parts at each of the " +
                             std::to_string(planner::GoalConfigurations::kTries) +
                             " joint configurations the planner tries (the last: " + goals.last_contact() +
                             "): a motion to it cannot be planned");
        fixed_parts->hold(std::nullopt);
        fixed_parts->update_object(object.id, object.shape.origin, false);
      }
    }
  }
  if (launch.started.cut)
    report.notes.push_back(launch.trees.task->file + ": the task starts more than " +
                           std::to_string(ontology::limits::started_skills) +
                           " skills on different values: what those past them carry is not judged (" +
                           ontology::limits::limit_text(ontology::limits::started_skills) + ")");
}

void check_reach(const runtime::WorldModel& scene, const sim::SceneSpec& objects, const std::string& scene_file,
                 const planner::ArmModel& arm, const planner::Joints& start, std::uint64_t seed,
                 runtime::Report& report) {
  const runtime::FrameIndex frames(scene);
  const double reach = arm.reach();
  const sim::ToolClearance tool(arm, objects);
  // The whole arm against the scene's fixed parts: what a skill can move may have moved away when the task gets
  // to a pose.
  sim::OdeCollisionChecker fixed_parts(arm, objects);
  fixed_parts_only(fixed_parts, objects);
  std::map<std::string, std::size_t> object_index;
  for (std::size_t i = 0; i < objects.objects.size(); ++i) object_index.emplace(objects.objects[i].id, i);
  for (const runtime::Element* pose : scene.of_class(S + "TransformationPose")) {
    const runtime::Element* carrier = carrying_object(scene, frames, *pose);
    const Eigen::Isometry3d target = element_pose(scene, frames, pose->id);
    // Not a finite position: a position that is not a number, which the scene's value checks report.
    if (!target.matrix().allFinite()) continue;
    const double distance = (target.translation() - arm.base_position()).norm();
    if (carrier == nullptr && distance > reach) {
      report.warning("out-of-reach", scene_file, pose->line,
                     named(scene, *pose) + " is " + runtime::number_text(distance) +
                         " m from the arm's base, and the arm reaches " + runtime::number_text(reach) +
                         " m: a motion to it cannot be planned");
      continue;
    }
    // What the gripper meets with the tcp there: a pose fixed in the world, the scene's fixed parts (what a skill
    // can move may have moved away); a pose that moves with an object, that object (the rest is elsewhere then).
    std::function<bool(std::size_t)> among = [&](std::size_t i) { return objects.objects[i].mass <= 0; };
    if (carrier != nullptr) {
      const auto it = object_index.find(carrier->id);
      if (it == object_index.end()) continue;  // the object has no shape
      among = [i = it->second](std::size_t o) { return o == i; };
    }
    const std::string open = tool.touches(target, arm.finger_travel(), among);
    if (open.empty()) {
      // The whole arm only where the pose is fixed: one that moves with an object is where the object will be.
      if (carrier == nullptr) check_goals(scene, *pose, target, scene_file, arm, fixed_parts, start, seed, report);
      continue;
    }
    // Closed, the fingers may clear it: then a motion with the gripper open fails (the library's pick comes to its
    // poses open, and its place leaves them open). A contact only closed is a grasp, and not reported.
    const std::string closed = tool.touches(target, 0, among);
    std::string contacts = open + " whether the fingers are open or closed: a motion to it";
    if (closed.empty())
      contacts = open + " with the fingers open (closed, they clear it): a motion to it with the gripper open";
    else if (closed != open)
      contacts = open + " with the fingers open, and " + closed + " closed: a motion to it";
    report.warning("pose-in-collision", scene_file, pose->line,
                   named(scene, *pose) + ": with the tool centre point there, " + contacts + " cannot be planned");
  }
}

void check_overlaps(const runtime::WorldModel& scene, const sim::SceneSpec& objects, const std::string& scene_file,
                    runtime::Report& report) {
  const sim::Overlaps found = sim::overlaps(objects, kOverlapTolerance, kOverlapsReported);
  for (const sim::Overlap& o : found.first) {
    // At the line of the one that moves (of the first, where both do).
    const bool a_moves = objects.objects[o.a].mass > 0;
    const runtime::Element* moving = scene.find(objects.objects[a_moves ? o.a : o.b].id);
    const runtime::Element* other = scene.find(objects.objects[a_moves ? o.b : o.a].id);
    const std::size_t moving_index = a_moves ? o.a : o.b;
    std::string how = " is " + runtime::number_text(o.depth) + " m into ";
    if (o.centre_of >= 0)
      how = static_cast<std::size_t>(o.centre_of) == moving_index ? " has its centre inside " : " holds the centre of ";
    const std::string then = o.centre_of >= 0 ? "the simulation starts with one inside the other"
                                              : "the simulation pushes it out as it starts";
    report.warning("overlap", scene_file, moving->line,
                   named(scene, *moving) + how + named(scene, *other) + " as the scene places them: " + then);
  }
  if (found.total > found.first.size())
    report.notes.push_back(scene_file + ": " + std::to_string(found.total - found.first.size()) +
                           " more overlaps of the scene's shapes are not listed");
}

void check_start(const runtime::WorldModel& scene, const sim::SceneSpec& objects, const std::string& scene_file,
                 const planner::ArmModel& arm, const runtime::Element& arm_device, const planner::Joints& q0,
                 runtime::Report& report) {
  const sim::OdeCollisionChecker checker(arm, objects);
  const std::string contact = checker.describe(q0);
  if (contact.empty()) return;
  std::string by_design;
  if (const auto links = checker.self_contact(q0)) {
    const auto name = [&](int l) { return arm.links()[static_cast<std::size_t>(l)].name; };
    by_design =
        "; if the two links touch by design, the robot's SRDF (--srdf) allows the pair: "
        "<disable_collisions link1=\"" +
        name(links->first) + "\" link2=\"" + name(links->second) + "\"/>";
  }
  report.error("start-in-collision", scene_file, arm_device.line,
               named(scene, arm_device) + " at its start configuration, the fingers open: " + contact +
                   ", and no motion can be planned from there" + by_design);
}

planner::Joints check_arm_and_scene(const runtime::WorldModel& scene, const sim::SceneSpec& objects,
                                    const std::string& scene_file, const planner::ArmModel& arm, std::uint64_t seed,
                                    runtime::Report& report, const runtime::CheckedLaunch* launch) {
  // Where the simulation will start the arm; without an arm device its home (run stops there: nothing to drive).
  const auto arms = scene.of_class(kArmDevice);
  const planner::Joints start = start_configuration(arm, scene, arms.empty() ? std::string() : arms.front()->id, seed);
  check_reach(scene, objects, scene_file, arm, start, seed, report);
  if (launch != nullptr) check_carried_objects(scene, objects, scene_file, arm, start, seed, *launch, report);
  check_overlaps(scene, objects, scene_file, report);
  if (!arms.empty()) check_start(scene, objects, scene_file, arm, *arms.front(), start, report);
  return start;
}

}  // namespace ezs::library
