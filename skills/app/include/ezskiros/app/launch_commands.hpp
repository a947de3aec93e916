// `check`, `run` and `demo`: the launch checks, and the task in the simulated workcell (skills/runtime,
// skills/library). Every program that runs skills offers check and run; `ezskiros` also the demo.
#pragma once

#include <string>

#include "ezskiros/app/command_line.hpp"
#include "ezskiros/runtime/launch_checker.hpp"
#include "ezskiros/runtime/skill_registry.hpp"

namespace ezs::app {

/// The ontology loaded at launch when no --ontology is given: the project's typed overlay, from the install
/// tree when installed, else from the source tree. The one definition for every command and launcher.
std::string default_ontology();

/// The ontology the skills were compiled against (the project's generated digest).
runtime::CompiledOntology compiled_ontology();

Subcommand check_command(const runtime::SkillRegistry& skills);
/// `run`, and `demo` (the built-in workcell and task; `on_record` writes the replay page next to its record).
Subcommand run_command(const runtime::SkillRegistry& skills);
Subcommand demo_command(const runtime::SkillRegistry& skills, std::function<void(const std::string&)> on_record);

}  // namespace ezs::app
