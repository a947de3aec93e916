#include "ezskiros/library/run_session.hpp"

#include <ezskiros/library/registry.hpp>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <ostream>

#include "ezskiros/library/compiled_ontology.hpp"
#include "ezskiros/library/reach_checks.hpp"
#include "ezskiros/library/recorder.hpp"
#include "ezskiros/library/stop_on_signal.hpp"
#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/planner/srdf.hpp"
#include "ezskiros/planner/urdf_resources.hpp"

namespace ezs::library {

namespace {

void save_record(const Recorder& recorder, const RunOptions& options, const std::string& outcome, std::ostream& out,
                 std::ostream& err) {
  if (options.record.empty()) return;
  try {
    recorder.save(options.record, options.seed, outcome);
    out << "record written to " << ontology::one_line(options.record) << "\n";
    if (options.on_record) options.on_record(options.record);
  } catch (const ontology::InputError& e) {
    err << e.what() << "\n";
  }
}

}  // namespace

RunOutcome run_session(const RunOptions& options, std::ostream& out, std::ostream& err) {
  RunOutcome outcome;
  static const runtime::SkillRegistry library_skills = registry();
  const runtime::SkillRegistry& skills = options.skills != nullptr ? *options.skills : library_skills;
  try {
    outcome.loaded =
        std::make_unique<runtime::LoadedLaunch>(runtime::load_launch(options.launch, options.default_ontology));
  } catch (const ontology::InputError& e) {
    err << e.what() << "\n";
    return outcome;
  }
  runtime::LoadedLaunch& l = *outcome.loaded;
  if (!l.task) {
    err << "ezskiros run: --task is required\n";
    return outcome;
  }
  std::optional<planner::ArmModel> arm;
  try {
    arm = load_robot(l.scene ? with_scene_robot(options.robot, *l.scene, l.scene_file) : options.robot, err);
  } catch (const ontology::InputError& e) {  // the URDF's errors: "FILE:LINE: error: ...", on one line already
    err << e.what() << "\n";
    return outcome;
  } catch (const std::runtime_error& e) {  // a mesh file's
    err << "error: " << ontology::one_line(e.what()) << "\n";
    return outcome;
  }
  // The trees are built once, here: the checks read them and the executor runs them.
  runtime::CheckedLaunch checked = runtime::check_loaded(l, skills, compiled_ontology(), l.config);
  // What only `run` knows: the arm, and the simulation. Only a scene the launch checks accept: ODE aborts on a
  // shape at a position that is not a number (the scene's non-finite-number error). The scene's shapes are
  // converted once: what these checks judge is what the simulation is built from.
  sim::SceneSpec shapes;
  planner::Joints start;
  if (l.scene && !checked.report.has_errors()) {
    shapes = scene_from_world(*l.scene);
    start = check_arm_and_scene(*l.scene, shapes, l.scene_file, *arm, options.seed, checked.report, &checked);
  }
  outcome.report = checked.report;
  if (!outcome.report.problems.empty() || options.launch.format == "json")
    out << (options.launch.format == "json" ? runtime::format_json(outcome.report)
                                            : runtime::format_text(outcome.report));
  Recorder recorder(&out, options.quiet);
  if (!outcome.report.problems.empty()) recorder.set_report(outcome.report);
  if (outcome.report.has_errors()) {
    out << "ezskiros run: refused: problems found at launch; nothing moved\n";
    save_record(recorder, options, "refused at launch", out, err);
    outcome.exit_code = 1;
    return outcome;
  }

  // The arm the task drives: the scene's arm device.
  const auto arms = l.scene->of_class(kArmDevice);
  if (arms.empty()) {
    err << ontology::one_line(l.scene_file) << ": error: the scene has no rparts:ArmDevice to drive\n";
    return outcome;
  }
  outcome.environment = std::make_unique<SimEnvironment>(std::move(shapes), start, options.seed, std::move(*arm));
  SimEnvironment& env = *outcome.environment;
  if (options.disturbance) env.schedule(*options.disturbance);
  recorder.describe(env.arm(), env.scene());
  int ticks = 0;
  env.after_tick = [&](const sim::SimWorld& s) {
    if (ticks++ % 5 == 0) recorder.sample(s);
  };
  env.after_plan = [&](double t, const planner::PlanResult& r) { recorder.on_plan(t, r); };
  recorder.sample(env.sim());
  // The library's primitives, and those of the launcher's own list (ezs::runtime::PrimitiveOf<S>).
  std::map<std::string, runtime::PrimitiveFactory> implementations = primitives();
  implementations.merge(skills.implementations());
  runtime::Executor executor(std::move(implementations), *l.scene, env, recorder);
  outcome.simulated = true;
  int signal = 0;
  {
    const StopOnSignal stop(executor);
    outcome.result = executor.run(checked.trees);
    signal = stop.received();
  }
  if (outcome.result.status != runtime::Status::success) env.settle(*l.scene, recorder);
  recorder.sample(env.sim());
  if (outcome.result.preempted) {
    out << "task '" << ontology::one_line(l.task->name) << "' preempted by signal " << signal << " after "
        << outcome.result.time << " s simulated; every running skill was preempted\n";
    save_record(recorder, options, "preempted", out, err);
    out.flush();
    outcome.exit_code = 128 + (signal != 0 ? signal : SIGINT);
    return outcome;
  }
  const bool ok = outcome.result.status == runtime::Status::success;
  // The task's name whole (a fixed buffer cut long ones), on one line like every line `run` prints.
  char figures[128];
  std::snprintf(figures, sizeof figures, " after %.2f s simulated (%d plans, seed %llu)", outcome.result.time,
                env.plans(), static_cast<unsigned long long>(options.seed));
  out << ontology::one_line("task '" + l.task->name + "' " + (ok ? "succeeded" : "failed") + figures +
                            (ok ? "" : ": " + outcome.result.failure))
      << "\n";
  save_record(recorder, options, ok ? "success" : "failure: " + outcome.result.failure, out, err);
  outcome.exit_code = ok ? 0 : 1;
  return outcome;
}

std::string demo_arm_urdf() {
  return runtime::data_file("ezs_ur5.urdf", EZS_ARM_URDF);
}

planner::ArmModel load_robot(const RobotOptions& robot, std::ostream& err) {
  const std::vector<std::string> paths = package_search_path(robot);
  const std::string urdf = robot.urdf.empty() ? demo_arm_urdf() : robot.urdf;
  planner::ArmModel arm = planner::ArmModel::from_urdf(urdf, robot.tip, paths);
  if (robot.convex_hulls) arm.use_convex_hulls();
  if (arm.finger_limits().empty()) {
    err << "note: "
        << ontology::one_line(urdf + ": no finger joints hang off the chain to '" +
                              arm.links()[static_cast<std::size_t>(arm.tip_link())].name + "'")
        << ": mounted ezskiros's parallel gripper there (docs/sim-planner.md)\n";
    arm.mount_parallel_gripper();
  }
  // After the gripper is mounted: the SRDF may name its links too.
  if (!robot.srdf.empty()) arm.ignore_collisions(planner::read_srdf(robot.srdf));
  for (const auto& w : arm.warnings()) err << "warning: " << ontology::one_line(w) << "\n";
  return arm;
}

std::string demo_scene() {
  return runtime::data_file("demo/workcell.turtle", std::string(EZS_DEMO_DIR) + "/workcell.turtle");
}
std::string demo_task() {
  return runtime::data_file("demo/pick_and_place.xml", std::string(EZS_DEMO_DIR) + "/pick_and_place.xml");
}

}  // namespace ezs::library
