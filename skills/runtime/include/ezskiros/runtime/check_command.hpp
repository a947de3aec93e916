// What `ezskiros check` does (its command line is skills/app's): load the ontology, the scene and the task,
// and run the launch checks.
#pragma once

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/runtime/launch_checker.hpp"

namespace ezs::runtime {

/// Everything a launch needs, loaded: what `check` checks and `run` executes.
/// Movable: the world model points at the ontology, which therefore lives on the heap.
struct LoadedLaunch {
  std::unique_ptr<ontology::OntologyModel> ontology;
  std::unique_ptr<WorldModel> scene;
  std::string scene_file;
  std::optional<Task> task;
  std::vector<ontology::Diagnostics::Warning> load_warnings;  // from reading the ontology and scene files
  LaunchConfig config;  // the configuration file's values, then the options' (a later value wins)
};

struct LaunchOptions {
  std::string scene, task;
  std::vector<std::string> ontologies;  // empty: the default ontology
  std::vector<std::string> search_path;
  std::string format = "text";
  std::string config_file;  // --config-file: YAML (config_file.hpp)
  LaunchConfig config;      // --config KEY=VALUE: overrides the file's values
};

/// Loads ontology + scene (its schema part joins the ontology) + task + configuration file. Throws
/// ontology::InputError.
LoadedLaunch load_launch(const LaunchOptions& options, const std::string& default_ontology);

/// The launch checks on what `loaded` holds: the one place LaunchInputs are assembled from a loaded launch
/// (check and run both call it).
CheckedLaunch check_loaded(const LoadedLaunch& loaded, const SkillRegistry& skills, const CompiledOntology& compiled,
                           const LaunchConfig& config);

/// The launch checks on the files `options` names. Throws ontology::InputError for unusable input.
Report check(const LaunchOptions& options, const SkillRegistry& skills, const CompiledOntology& compiled,
             const std::string& default_ontology);

/// A data file of an installed ezskiros (PREFIX/share/ezskiros/NAME beside PREFIX/bin/ezskiros), else
/// `in_source`, the source tree's copy: an installed `ezskiros demo` runs outside the source tree.
std::string data_file(const std::string& name, const std::string& in_source);

}  // namespace ezs::runtime
