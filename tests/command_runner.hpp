// Runs one subcommand of the command layer (skills/app) as `ezskiros <command> ARGS...` would, capturing
// its output and exit code.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "ezskiros/app/command_line.hpp"

namespace ezs_test {

struct CommandRun {
  int code;
  std::string out, err;
};

inline CommandRun run_command(const ezs::app::Subcommand& command, std::vector<std::string> args) {
  args.insert(args.begin(), command.name);
  std::ostringstream out, err;
  const int code = ezs::app::run({"ezskiros", {command}, ""}, args, out, err);
  return {code, out.str(), err.str()};
}

}  // namespace ezs_test
