#include "ezskiros/library/reach_checks.hpp"

#include <cmath>

#include "ezskiros/library/sim_environment.hpp"
#include "ezskiros/runtime/frames.hpp"
#include "ezskiros/runtime/literals.hpp"

namespace ezs::library {

namespace {
const std::string S = "http://rvmi.aau.dk/ontologies/skiros.owl#";

/// Whether `e` or a frame above it is an object a skill can move: a pose given in its frame moves with it.
bool moves_with_an_object(const runtime::WorldModel& w, const runtime::FrameIndex& frames, const runtime::Element& e) {
  const runtime::Element* at = &e;
  for (int depth = 0; at != nullptr && depth < runtime::FrameIndex::max_depth; ++depth) {
    if (w.is_a(*at, S + "Manipulatable")) return true;
    at = frames.parent(w, *at);
  }
  return false;
}
}  // namespace

void check_reach(const runtime::WorldModel& scene, const std::string& scene_file, const planner::ArmModel& arm,
                 runtime::Report& report) {
  const runtime::FrameIndex frames(scene);
  const double reach = arm.reach();
  for (const runtime::Element* pose : scene.of_class(S + "TransformationPose")) {
    if (moves_with_an_object(scene, frames, *pose)) continue;
    const double distance = (element_frame(scene, frames, pose->id).translation() - arm.base_position()).norm();
    // Not a finite distance: a position that is not a number, which the scene's value checks report.
    if (!std::isfinite(distance) || distance <= reach) continue;
    report.warning("out-of-reach", scene_file, pose->line,
                   scene.curie(pose->id) + (pose->label.empty() ? "" : " (" + pose->label + ")") + " is " +
                       runtime::number_text(distance) + " m from the arm's base, and the arm reaches " +
                       runtime::number_text(reach) + " m: a motion to it cannot be planned");
  }
}

}  // namespace ezs::library
