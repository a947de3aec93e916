// Runs the launch checks on scene and task texts (the demo workcell with one seeded mistake each).
#pragma once

#include <ezskiros/library/registry.hpp>

#include <fstream>
#include <sstream>
#include <string>

#include "../test_support.hpp"
#include "ezskiros/library/compiled_ontology.hpp"
#include "ezskiros/runtime/check_command.hpp"

namespace ezs_test {

inline std::string demo_scene() {
  return slurp(std::string(EZS_DEMO_DIR) + "/workcell.turtle");
}
inline std::string demo_task() {
  return slurp(std::string(EZS_DEMO_DIR) + "/pick_and_place.xml");
}

/// `text` with the first occurrence of `from` replaced (the test fails loudly if it is not there).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("fixture: '" + from + "' not found");
  return text.replace(at, from.size(), to);
}

inline ezs::runtime::CompiledOntology compiled() {
  return ezs::library::compiled_ontology();
}

/// The one problem of `report` with this code (throws, printing the report, if there is not exactly one).
inline const ezs::runtime::Problem& only_problem(const ezs::runtime::Report& report, const std::string& code) {
  const ezs::runtime::Problem* found = nullptr;
  int n = 0;
  for (const auto& p : report.problems)
    if (p.code == code) {
      found = &p;
      ++n;
    }
  if (n != 1)
    throw std::runtime_error("expected one '" + code + "' problem, found " + std::to_string(n) + ":\n" +
                             ezs::runtime::format_text(report));
  return *found;
}

struct LaunchRun {
  ezs::runtime::Report report;
  ezs::runtime::StartedSkills started;  // CheckedLaunch::started
  std::string scene_file, task_file;
  [[nodiscard]] const ezs::runtime::Problem& only(const std::string& code) const { return only_problem(report, code); }
};

/// `skills`: the skills the launch knows (the library's without it).
inline LaunchRun run_checks(const std::string& scene, const std::string& task, const std::string& tag,
                            ezs::LaunchConfig config = {}, const ezs::runtime::SkillRegistry* skills = nullptr) {
  static int counter = 0;
  const std::string dir = std::filesystem::temp_directory_path() / ("ezs_launch_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  LaunchRun r;
  r.scene_file = dir + "/" + tag + std::to_string(++counter) + ".turtle";
  r.task_file = dir + "/" + tag + std::to_string(counter) + ".xml";
  std::ofstream(r.scene_file) << scene;
  std::ofstream(r.task_file) << task;
  ezs::runtime::LaunchOptions o;
  o.scene = r.scene_file;
  o.task = r.task_file;
  o.config = config;
  auto loaded = ezs::runtime::load_launch(o, EZS_PROJECT_ONTOLOGY);
  static const ezs::runtime::SkillRegistry library = ezs::library::registry();
  ezs::runtime::LaunchInputs in;
  in.skills = skills != nullptr ? skills : &library;
  in.compiled = compiled();
  in.loaded = loaded.ontology.get();
  in.scene = loaded.scene.get();
  in.scene_file = r.scene_file;
  in.task = &*loaded.task;
  in.config = config;
  ezs::runtime::CheckedLaunch checked = ezs::runtime::check_launch_trees(in);
  r.report = std::move(checked.report);
  r.started = std::move(checked.started);
  return r;
}

}  // namespace ezs_test
