// The command layer's conventions, shared by every command: --help prints the command's options and exits 0;
// a usage error names the command and the problem, says where help is, and exits 64; the first argument
// selects the command unless the program has an implicit one.
#include <doctest/doctest.h>

#include <sstream>

#include "../command_runner.hpp"
#include "ezskiros/app/command_line.hpp"
#include "ezskiros/app/gen_command.hpp"

namespace {
ezs_test::CommandRun run(const ezs::app::Program& p, const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int code = ezs::app::run(p, args, out, err);
  return {code, out.str(), err.str()};
}
const ezs::app::Program kTool{"tool", {ezs::app::gen_command()}, ""};
const ezs::app::Program kGen{"ezskiros-gen", {ezs::app::gen_command()}, "gen"};
}  // namespace

TEST_CASE("no command, an unknown command: usage errors") {
  const auto none = run(kTool, {});
  CHECK(none.code == ezs::app::exit_code::usage);
  CHECK(none.err.find("tool: ") == 0);
  const auto unknown = run(kTool, {"frobnicate"});
  CHECK(unknown.code == ezs::app::exit_code::usage);
  CHECK(unknown.err.find("tool: ") == 0);
  CHECK(unknown.err.ends_with("Run 'tool --help' for its options.\n"));
  // The argument is quoted back on the line of the error, its line break shown: no line of its own.
  const auto broken = run(kTool, {"gen", "--owl", "x", "--out", "y", "--frob\nerror: nicate"});
  CHECK(broken.err ==
        "tool gen: The following argument was not expected: --frob<U+000A>error: nicate\nRun 'tool gen --help' for its "
        "options.\n");
}

TEST_CASE("--help: the program's commands, or one command's options, exit 0") {
  const auto top = run(kTool, {"--help"});
  CHECK(top.code == 0);
  CHECK(top.out.find("gen") != std::string::npos);
  const auto sub = run(kTool, {"gen", "--help"});
  CHECK(sub.code == 0);
  CHECK(sub.out.find("--search-path") != std::string::npos);
  CHECK(sub.out.find("Exit 0: written") != std::string::npos);
}

TEST_CASE("a program with an implicit command takes its options directly (ezskiros-gen)") {
  const auto missing = run(kGen, {"--owl", "/nonexistent/a.owl", "--out", "/tmp/ezs_gen_implicit"});
  CHECK(missing.code == ezs::app::exit_code::unusable_input);
  CHECK(missing.err == "/nonexistent/a.owl: error: cannot open file: no such file\n");
  const auto usage = run(kGen, {"--out", "/tmp/x"});
  CHECK(usage.code == ezs::app::exit_code::usage);
  CHECK(usage.err == "ezskiros-gen gen: --owl is required\nRun 'ezskiros-gen gen --help' for its options.\n");
}
