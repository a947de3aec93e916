// libFuzzer: a scene that passes the launch checks reaches the simulation. The input is Turtle appended to the
// demo workcell (so most inputs keep an arm and a table and add or override elements); when the checks report no
// error, run's own checks of the arm and the scene (check_arm_and_scene: check_reach, check_carried_objects for
// the task's place, check_overlaps, check_start, which hand the scene's shapes to ODE) run on it, and the ODE world
// is built from it and stepped. Whatever the checks let through must simulate without a signal: the simulation
// asserts nothing a launch check could have refused.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include "ezskiros/library/reach_checks.hpp"
#include "ezskiros/library/run_session.hpp"
#include "ezskiros/library/sim_environment.hpp"
#include "fuzz_launch_support.hpp"

namespace {
const std::string& workcell() {
  static const std::string w = [] {
    std::ifstream in(std::string(EZS_DEMO_DIR) + "/workcell.turtle");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }();
  return w;
}
// The demo's pick then place: the place is what check_carried_objects judges, the cup in the gripper.
const std::string kTask =
    "<task name=\"t\"><sequence_star><skill type=\"pick\" Object=\"skiros:Product-9\" "
    "Gripper=\"rparts:GripperEffector-5\"/><skill type=\"place\" Object=\"skiros:Product-9\" "
    "Gripper=\"rparts:GripperEffector-5\" PlacingLocation=\"skiros:TableSpot-7\"/></sequence_star></task>";
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string scene = workcell() + "\n" + std::string(reinterpret_cast<const char*>(data), size);
  try {
    const ezs_fuzz::CheckedLaunch c = ezs_fuzz::check_texts(scene, kTask);
    if (c.checked.report.has_errors()) return 0;
    // The demo's own arm, read once: the input is the scene, not the robot.
    static const ezs::planner::ArmModel arm = ezs::planner::ArmModel::from_urdf(ezs::library::demo_arm_urdf());
    // As run_session does: the shapes converted once, for the checks and the simulation.
    ezs::sim::SceneSpec shapes = ezs::library::scene_from_world(*c.world);
    ezs::runtime::Report report;
    const ezs::planner::Joints start =
        ezs::library::check_arm_and_scene(*c.world, shapes, "scene", arm, 1, report, &c.checked);
    ezs::library::SimEnvironment env(std::move(shapes), start, 1, arm);
    for (int i = 0; i < 20; ++i) env.advance();
  } catch (const ezs::ontology::InputError&) {
  }
  return 0;
}
