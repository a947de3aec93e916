// The `ezskiros` command. Subcommands dispatch to the libraries that own them.
#include <iostream>
#include <string>
#include <vector>

#include "ezskiros/codegen/generate.hpp"

namespace {
constexpr const char* kUsage =
    "usage: ezskiros <command> [options]\n"
    "  gen   --owl FILE... --out DIR    generate C++ headers from OWL/Turtle ontologies\n"
    "Run 'ezskiros <command> --help' for a command's options.\n";
}

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << kUsage;
    return 1;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  if (command == "gen") return ezs::codegen::generator_main(args, std::cout, std::cerr);
  if (command == "--help" || command == "-h") {
    std::cout << kUsage;
    return 0;
  }
  std::cerr << "ezskiros: unknown command '" << command << "'\n" << kUsage;
  return 1;
}
