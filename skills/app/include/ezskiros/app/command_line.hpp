// The one command layer: every command of `ezskiros`, `ezskiros-gen` and a user's launcher (`ezs::launch`) is
// a subcommand defined here on CLI11, with one usage style, `--help` on each, and the exit codes of
// exit_codes.hpp. A program is the list of subcommands it offers: launchers offer check and run, `ezskiros`
// everything, so a launcher links neither the header writer nor the viewer.
#pragma once

#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "ezskiros/app/exit_codes.hpp"

namespace CLI {
class App;
}

namespace ezs::app {

/// Where a subcommand writes, and the exit code it leaves.
struct Streams {
  std::ostream& out;
  std::ostream& err;
};

/// One subcommand: `define` adds its options to `sub` and sets its callback, which runs the command and
/// stores its exit code in `*code`.
struct Subcommand {
  std::string name, summary;
  std::function<void(CLI::App& sub, Streams streams, std::shared_ptr<int> code)> define;
};

struct Program {
  std::string name;  // as shown in usage texts: "ezskiros", "ezskiros-gen", the launcher's name
  std::vector<Subcommand> commands;
  /// Runs this subcommand when the first argument names none (ezskiros-gen is `gen` alone), or "".
  std::string implicit;
};

/// Parses `args` (without the program name), runs the subcommand and returns its exit code. Usage errors
/// print the problem and the subcommand's usage to err and return exit_code::usage; --help prints to out.
int run(const Program& program, const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// For main(): argv as a vector, without the program name.
std::vector<std::string> arguments(int argc, char** argv);

}  // namespace ezs::app
