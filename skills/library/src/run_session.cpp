#include "ezskiros/library/run_session.hpp"

#include <ezskiros/library/registry.hpp>
#include <ezskiros/onto/skiros_digest.hpp>

#include <csignal>
#include <cstdio>
#include <ostream>

#include "ezskiros/library/recorder.hpp"
#include "ezskiros/library/stop_on_signal.hpp"

namespace ezs::library {

namespace {
constexpr const char* kRunUsage =
    "usage: ezskiros run --scene FILE --task FILE [--record FILE] [--seed N] [--quiet] [--ontology FILE...]\n"
    "  The launch-time checks, then the task in the simulated workcell. Exit 0: the task succeeded; 1: refused at\n"
    "  launch or the task failed; 2: unusable input; 128+N: stopped by signal N (SIGINT 130, SIGTERM 143): the\n"
    "  running skills were preempted and the record written (a second signal exits at once).\n";

void save_record(const Recorder& recorder, const RunOptions& options, const std::string& outcome, std::ostream& out,
                 std::ostream& err) {
  if (options.record.empty()) return;
  try {
    recorder.save(options.record, options.seed, outcome);
    out << "record written to " << options.record << "\n";
    if (options.on_record) options.on_record(options.record);
  } catch (const ontology::InputError& e) {
    err << e.what() << "\n";
  }
}

runtime::CompiledOntology compiled() {
  return {ezs_gen_skiros::digest_fingerprint, ezs_gen_skiros::digest, std::size(ezs_gen_skiros::digest)};
}
}  // namespace

RunOutcome run_session(const RunOptions& options, std::ostream& out, std::ostream& err) {
  RunOutcome outcome;
  static const runtime::SkillRegistry library_skills = registry();
  const runtime::SkillRegistry& skills = options.skills != nullptr ? *options.skills : library_skills;
  try {
    outcome.loaded =
        std::make_unique<runtime::LoadedLaunch>(runtime::load_launch(options.launch, EZS_DEFAULT_ONTOLOGY));
  } catch (const ontology::InputError& e) {
    err << e.what() << "\n";
    return outcome;
  }
  runtime::LoadedLaunch& l = *outcome.loaded;
  if (!l.task) {
    err << "ezskiros run: --task is required\n";
    return outcome;
  }
  runtime::LaunchInputs in;
  in.skills = &skills;
  in.compiled = compiled();
  in.loaded = l.ontology.get();
  in.scene = l.scene.get();
  in.scene_file = l.scene_file;
  in.task = &*l.task;
  in.config = options.launch.config;
  outcome.report = runtime::check_launch(in);
  if (!outcome.report.problems.empty()) out << runtime::format_text(outcome.report);
  Recorder recorder(&out, options.quiet);
  if (!outcome.report.problems.empty()) recorder.set_report(outcome.report);
  if (outcome.report.has_errors()) {
    out << "ezskiros run: refused: problems found at launch; nothing moved\n";
    save_record(recorder, options, "refused at launch", out, err);
    outcome.exit_code = 1;
    return outcome;
  }

  // The arm the task drives: the scene's arm device.
  const auto arms = l.scene->of_class("http://www.inf.ufrgs.br/phi-group/ontologies/RParts.owl#ArmDevice");
  if (arms.empty()) {
    err << l.scene_file << ": error: the scene has no rparts:ArmDevice to drive\n";
    return outcome;
  }
  outcome.environment = std::make_unique<SimEnvironment>(*l.scene, arms.front()->id, options.seed);
  SimEnvironment& env = *outcome.environment;
  if (options.disturbance) env.schedule(*options.disturbance);
  recorder.describe(env.arm(), env.scene());
  int ticks = 0;
  env.after_tick = [&](const sim::SimWorld& s) {
    if (ticks++ % 5 == 0) recorder.sample(s);
  };
  env.after_plan = [&](double t, const planner::PlanResult& r) { recorder.on_plan(t, r); };
  recorder.sample(env.sim());
  runtime::Executor executor(skills, primitives(), *l.scene, env, recorder);
  outcome.simulated = true;
  int signal = 0;
  {
    const StopOnSignal stop(executor);
    outcome.result = executor.run(*l.task);
    signal = stop.received();
  }
  if (outcome.result.status != runtime::Status::success) env.settle(*l.scene, recorder);
  recorder.sample(env.sim());
  if (outcome.result.preempted) {
    out << "task '" << l.task->name << "' preempted by signal " << signal << " after " << outcome.result.time
        << " s simulated; every running skill was preempted\n";
    save_record(recorder, options, "preempted", out, err);
    out.flush();
    outcome.exit_code = 128 + (signal != 0 ? signal : SIGINT);
    return outcome;
  }
  const bool ok = outcome.result.status == runtime::Status::success;
  char summary[256];
  std::snprintf(summary, sizeof summary, "task '%s' %s after %.2f s simulated (%d plans, seed %llu)",
                l.task->name.c_str(), ok ? "succeeded" : "failed", outcome.result.time, env.plans(),
                static_cast<unsigned long long>(options.seed));
  out << summary << (ok ? "" : ": " + outcome.result.failure) << "\n";
  save_record(recorder, options, ok ? "success" : "failure: " + outcome.result.failure, out, err);
  outcome.exit_code = ok ? 0 : 1;
  return outcome;
}

namespace {
int parse_run(const std::vector<std::string>& args, RunOptions& o, std::ostream& err) {
  std::vector<std::string> rest;
  if (const std::string e = runtime::parse_launch_options(args, o.launch, rest); !e.empty()) {
    err << "ezskiros run: " << e << "\n" << kRunUsage;
    return 2;
  }
  for (std::size_t i = 0; i < rest.size(); ++i) {
    if (rest[i] == "--record" && i + 1 < rest.size()) {
      o.record = rest[++i];
    } else if (rest[i] == "--seed" && i + 1 < rest.size()) {
      char* end = nullptr;
      o.seed = std::strtoull(rest[++i].c_str(), &end, 10);
      if (*end != '\0') {
        err << "ezskiros run: --seed needs a number\n";
        return 2;
      }
    } else if (rest[i] == "--quiet") {
      o.quiet = true;
    } else {
      err << "ezskiros run: unknown argument '" << rest[i] << "'\n" << kRunUsage;
      return 2;
    }
  }
  return 0;
}
}  // namespace

int run_main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
             const runtime::SkillRegistry* skills) {
  RunOptions o;
  o.skills = skills;
  if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
    out << kRunUsage;
    return 0;
  }
  if (const int rc = parse_run(args, o, err); rc != 0) return rc;
  if (o.launch.scene.empty() || o.launch.task.empty()) {
    err << "ezskiros run: --scene and --task are required\n" << kRunUsage;
    return 2;
  }
  return run_session(o, out, err).exit_code;
}

int demo_main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
              const RecordWritten& on_record) {
  RunOptions o;
  if (const int rc = parse_run(args, o, err); rc != 0) return rc;
  if (o.record.empty()) o.record = "demo-record.json";
  o.on_record = on_record;
  if (o.launch.scene.empty()) o.launch.scene = std::string(EZS_DEMO_DIR) + "/workcell.turtle";
  if (o.launch.task.empty()) o.launch.task = std::string(EZS_DEMO_DIR) + "/pick_and_place.xml";
  out << "ezskiros demo: pick the cup from spot_a and place it on spot_b, past the wall\n  scene " << o.launch.scene
      << "\n  task  " << o.launch.task << "\n";
  return run_session(o, out, err).exit_code;
}

}  // namespace ezs::library
