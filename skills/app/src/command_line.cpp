#include "ezskiros/app/command_line.hpp"

#include <CLI/CLI.hpp>

#include <ostream>

#include "ezskiros/ontology/diagnostics.hpp"

namespace ezs::app {

std::vector<std::string> arguments(int argc, char** argv) {
  return argc > 1 ? std::vector<std::string>(argv + 1, argv + argc) : std::vector<std::string>{};
}

int run(const Program& program, const std::vector<std::string>& given, std::ostream& out, std::ostream& err) {
  std::vector<std::string> args = given;
  const bool names_command = !args.empty() && std::any_of(program.commands.begin(), program.commands.end(),
                                                          [&](const Subcommand& c) { return c.name == args[0]; });
  if (!program.implicit.empty() && !names_command) args.insert(args.begin(), program.implicit);

  CLI::App app(program.name + ": SkiROS2 skills checked before the robot moves", program.name);
  app.require_subcommand(1);
  app.fallthrough(false);
  auto code = std::make_shared<int>(exit_code::ok);
  for (const auto& c : program.commands) {
    CLI::App* sub = app.add_subcommand(c.name, c.summary);
    c.define(*sub, Streams{out, err}, code);
  }
  // CLI11 parses the arguments in reverse order, as argv would be after the program name.
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    const CLI::App* asked = &app;
    for (const CLI::App* s : app.get_subcommands()) asked = s;
    out << asked->help();
    return exit_code::ok;
  } catch (const CLI::ParseError& e) {
    const CLI::App* failed = &app;
    for (const CLI::App* s : app.get_subcommands()) failed = s;
    const std::string who = failed == &app ? program.name : program.name + " " + failed->get_name();
    // One line: CLI11 quotes the arguments it refuses, and an argument may hold a line break.
    err << who << ": " << ontology::one_line(e.what()) << "\nRun '" << who << " --help' for its options.\n";
    return exit_code::usage;
  }
  return *code;
}

}  // namespace ezs::app
