// What `ezskiros run` and `ezskiros demo` do (their command line is skills/app's): the launch-time checks, then
// the task in the simulated workcell, with progress on the terminal and, with a record file, the run as data.
#pragma once

#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ezskiros/library/robot_options.hpp"
#include "ezskiros/library/sim_environment.hpp"
#include "ezskiros/runtime/check_command.hpp"

namespace ezs::library {

struct RunOptions {
  runtime::LaunchOptions launch;
  RobotOptions robot;
  std::string record;  // a JSON file to write the run to (docs/record-format.md), or empty
  std::uint64_t seed = 1;
  bool quiet = false;
  std::optional<Disturbance> disturbance;             // for tests: knock the held object out at a time
  const runtime::SkillRegistry* skills = nullptr;     // the skills the task may use (default: the library)
  std::function<void(const std::string&)> on_record;  // after the record was written
  std::string default_ontology;                       // loaded when launch.ontologies is empty
};

struct RunOutcome {
  int exit_code = 2;  // app::exit_code: 0 succeeded; 1 refused at launch or failed; 2 unusable input; 128+N signal
  runtime::Report report;
  runtime::ExecutionResult result;
  bool simulated = false;  // false when the launch checks refused the run
  std::unique_ptr<runtime::LoadedLaunch> loaded;
  std::unique_ptr<SimEnvironment> environment;
};

RunOutcome run_session(const RunOptions& options, std::ostream& out, std::ostream& err);

/// Reads the robot: its arm model, with what reading it warned about printed to `err`. Throws
/// std::runtime_error naming the URDF (and its line) for a robot the simulation cannot drive, one without a
/// gripper included.
planner::ArmModel load_robot(const RobotOptions& robot, std::ostream& err);

/// The demo's own arm (a UR5-class arm with a parallel gripper): installed beside the demo workcell
/// (share/ezskiros), else the source tree's.
std::string demo_arm_urdf();

/// The built-in workcell and task (skills/app/demo), for `ezskiros demo`.
std::string demo_scene();
std::string demo_task();

}  // namespace ezs::library
