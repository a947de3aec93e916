// The options check, run and demo share (--scene, --task, --ontology, --search-path, --config, --config-file,
// --format).
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "ezskiros/runtime/check_command.hpp"

namespace ezs::app {

/// --scene, --task, --ontology, --search-path, --config, --config-file, --format: what check and run share.
inline void add_launch_options(CLI::App& sub, runtime::LaunchOptions& o, std::vector<std::string>& config,
                               bool scene_required) {
  CLI::Option* scene = sub.add_option("--scene", o.scene, "the scene (SkiROS2 Turtle or RDF/XML)");
  if (scene_required) scene->required();
  sub.add_option("--task", o.task, "the task file (XML tree of skills)");
  sub.add_option("--ontology", o.ontologies, "ontology files to load instead of the default one")->expected(1, -1);
  sub.add_option("--search-path", o.search_path, "a directory where owl:imports are looked for");
  sub.add_option("--config", config, "a launch configuration value, KEY=VALUE (repeatable; overrides --config-file)")
      ->check([](const std::string& kv) {
        return kv.find('=') == std::string::npos ? std::string("--config needs KEY=VALUE") : std::string();
      });
  sub.add_option("--config-file", o.config_file,
                 "a launch configuration file (YAML, key: value; docs/launch-checks.md#the-configuration-file)");
  sub.add_option("--format", o.format, "the launch report as text or json")->check(CLI::IsMember({"text", "json"}));
}

inline void apply_config(const std::vector<std::string>& config, runtime::LaunchOptions& o) {
  for (const auto& kv : config) o.config.set(kv.substr(0, kv.find('=')), kv.substr(kv.find('=') + 1));
}

}  // namespace ezs::app
