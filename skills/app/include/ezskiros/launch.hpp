// A launcher for your own skills: `int main(int argc, char** argv) { return ezs::launch<Pick, Place>(argc, argv); }`
// The skill list is a type list: every skill's description (and the list: no two skills share a name) is
// checked at compile time; at launch the same program offers `check` and `run` (with the library's
// primitives in the simulated workcell), with the command line of `ezskiros` (docs/commands.md). Link
// ezskiros::launcher.
#pragma once

#include <ezskiros/library/registry.hpp>

#include <filesystem>
#include <iostream>
#include <string>

#include "ezskiros/app/command_line.hpp"
#include "ezskiros/app/launch_commands.hpp"

namespace ezs {

template <skill_description... Skills>
int launch(int argc, char** argv) {
  static_assert(check_descriptions<Skills...>(), "ezskiros: the launcher's skill list has a description error");
  static runtime::SkillRegistry skills = [] {
    runtime::SkillRegistry r = library::registry();
    (r.add<Skills>(), ...);
    return r;
  }();
  const std::string name = argc > 0 ? std::filesystem::path(argv[0]).filename().string() : "launcher";
  const app::Program program{name, {app::check_command(skills), app::run_command(skills)}, ""};
  return app::run(program, app::arguments(argc, argv), std::cout, std::cerr);
}

}  // namespace ezs
