// The launch configuration file (`--config-file`, docs/launch-checks.md#the-configuration-file): YAML, a
// mapping of keys to scalar values, read with yaml-cpp; nested mappings join their keys with dots.
#pragma once

#include <string>

#include <ezskiros/dsl/launch_config.hpp>

namespace ezs::runtime {

/// Adds the values of the configuration file `path` to `config`, each with its file and line. Throws
/// ontology::InputError naming the file and line: not YAML, not a mapping, a key that is not a name, a
/// value that is not a scalar, a key given twice, past the limits (docs/hardening.md, "Limits").
void read_config_file(const std::string& path, LaunchConfig& config);

/// The same for text read from `name`.
void read_config_text(const std::string& text, const std::string& name, LaunchConfig& config);

}  // namespace ezs::runtime
