#include <CLI/CLI.hpp>
#include <ostream>

#include "ezskiros/app/launch_commands.hpp"
#include "ezskiros/library/run_session.hpp"
#include "launch_options.hpp"

namespace ezs::app {

namespace {

struct RunArgs {
  library::RunOptions options;
  std::vector<std::string> config;
};

void add_run_options(CLI::App& sub, RunArgs& a) {
  sub.add_option("--record", a.options.record, "write the run to this JSON file (docs/record-format.md)");
  sub.add_option("--seed", a.options.seed, "the simulation's seed (runs are deterministic for a seed)");
  sub.add_flag("--quiet", a.options.quiet, "print no progress, only the outcome");
  sub.add_option("--robot", a.options.robot.urdf, "the robot to drive: a URDF file (default: the demo's own arm)");
  sub.add_option("--tip", a.options.robot.tip,
                 "the robot's tool centre point link (default: the tip of its longest serial chain)");
  sub.add_option("--srdf", a.options.robot.srdf,
                 "the robot's SRDF: its <disable_collisions> pairs of links are never checked against each other");
  sub.add_option("--package-path", a.options.robot.package_paths,
                 "where package:// files of the URDF are (repeatable; then ROS_PACKAGE_PATH)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sub.add_flag("--convex-hulls", a.options.robot.convex_hulls,
               "collide the URDF's collision meshes as their convex hulls (default: as triangle meshes)");
}

}  // namespace

Subcommand run_command(const runtime::SkillRegistry& skills) {
  return {"run", "the launch checks, then the task in the simulation", [&skills](CLI::App& sub, Streams io, auto code) {
            sub.footer(
                "The launch-time checks, then the task in the simulated workcell. Exit 0: the task succeeded; 1: "
                "refused at launch or the task failed; 2: unusable input; 64: usage error; 128+N: stopped by signal "
                "N (SIGINT 130, SIGTERM 143): the running skills were preempted and the record written (a second "
                "signal exits at once).");
            auto a = std::make_shared<RunArgs>();
            add_launch_options(sub, a->options.launch, a->config, true);
            sub.get_option("--task")->required();
            add_run_options(sub, *a);
            sub.callback([a, io, code, &skills] {
              apply_config(a->config, a->options.launch);
              a->options.skills = &skills;
              a->options.default_ontology = default_ontology();
              *code = library::run_session(a->options, io.out, io.err).exit_code;
            });
          }};
}

Subcommand demo_command(const runtime::SkillRegistry& skills, std::function<void(const std::string&)> on_record) {
  return {"demo", "the built-in pick-and-place workcell, recorded",
          [&skills, on_record](CLI::App& sub, Streams io, auto code) {
            sub.footer(
                "Picks the cup from one table spot and places it on the other, past a wall, in the built-in "
                "workcell; writes the record (default demo-record.json) and its replay page. Exit codes as run.");
            auto a = std::make_shared<RunArgs>();
            add_launch_options(sub, a->options.launch, a->config, false);
            add_run_options(sub, *a);
            sub.callback([a, io, code, &skills, on_record] {
              apply_config(a->config, a->options.launch);
              library::RunOptions& o = a->options;
              if (o.record.empty()) o.record = "demo-record.json";
              if (o.launch.scene.empty()) o.launch.scene = library::demo_scene();
              if (o.launch.task.empty()) o.launch.task = library::demo_task();
              o.on_record = on_record;
              o.skills = &skills;
              o.default_ontology = default_ontology();
              io.out << "ezskiros demo: pick the cup from spot_a and place it on spot_b, past the wall\n  scene "
                     << o.launch.scene << "\n  task  " << o.launch.task << "\n";
              *code = library::run_session(o, io.out, io.err).exit_code;
            });
          }};
}

}  // namespace ezs::app
