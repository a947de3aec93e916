// `ezskiros check`: load the ontology, the scene and the task, run the launch checks, print the report.
#pragma once

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ezskiros/runtime/launch_checker.hpp"

namespace ezs::runtime {

/// Everything a launch needs, loaded: what `check` checks and `run` executes.
/// Movable: the world model points at the ontology, which therefore lives on the heap.
struct LoadedLaunch {
  std::unique_ptr<ontology::OntologyModel> ontology;
  std::unique_ptr<WorldModel> scene;
  std::string scene_file;
  std::optional<Task> task;
};

struct LaunchOptions {
  std::string scene, task;
  std::vector<std::string> ontologies;   // empty: the default ontology
  std::vector<std::string> search_path;
  std::string format = "text";
  LaunchConfig config;
};

/// Parses the options shared by check and run; returns an error message, or empty.
std::string parse_launch_options(const std::vector<std::string>& args, LaunchOptions& options,
                                 std::vector<std::string>& rest);

/// Loads ontology + scene (its schema part joins the ontology) + task. Throws ontology::InputError.
LoadedLaunch load_launch(const LaunchOptions& options, const std::string& default_ontology);

/// Exit 0 clean, 1 problems found, 2 unusable input.
int check_main(const std::vector<std::string>& args, const SkillRegistry& skills, const CompiledOntology& compiled,
               const std::string& default_ontology, std::ostream& out, std::ostream& err);

}  // namespace ezs::runtime
