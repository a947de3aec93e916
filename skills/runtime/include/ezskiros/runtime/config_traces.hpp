// The symbolic trace of a configured compound skill (docs/launch-checks.md#configured-values): its expand() run
// once per combination of the alternatives of the choices it reads, every other read answered by the launch
// configuration. The traces are checked, never run: the running tree is the one the configuration selects
// (launch_trees.hpp).
#pragma once

#include <map>
#include <string>
#include <vector>

#include <ezskiros/dsl/launch_tree.hpp>

#include "ezskiros/runtime/skill_registry.hpp"

namespace ezs::runtime {

/// One trace: the alternative each choice was fixed to, and the tree expand() returned with them.
struct ConfigTrace {
  std::map<std::string, std::string> choices;
  any_tree tree;
  std::string failure;  // what expand() threw, if it did (the tree is then empty)
  /// Where it last read the configuration (a failure is usually that read's value).
  source_line last_read = no_source_line;
  std::vector<config_use> uses;  // what this trace read, in order
};

struct ConfigTraces {
  std::vector<ConfigTrace> traces;
  /// Every read of every trace, each (key, read, type, alternatives, line) once.
  std::vector<config_use> uses;
  /// More combinations than `bound`: the traces stopped there.
  bool cut = false;
};

/// Traces `skill` (a configured compound) with `config`: depth first over its choices, a choice's
/// alternatives in the order it lists them, at most `bound` traces.
ConfigTraces trace_configurations(const RegisteredSkill& skill, const LaunchConfig& config, std::size_t bound);

/// The same read: key, kind, type, alternatives, fallback, bounds and line.
bool same_use(const config_use& a, const config_use& b);

/// "mode=careful, grip=soft": the choices of a trace, for messages.
std::string describe_choices(const std::map<std::string, std::string>& choices);

}  // namespace ezs::runtime
