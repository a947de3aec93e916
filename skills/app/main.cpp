// The `ezskiros` command, with the skill library built in. Subcommands dispatch to the libraries that own them.
#include <ezskiros/library/registry.hpp>
#include <ezskiros/onto/skiros_digest.hpp>

#include <iostream>
#include <string>
#include <vector>

#include "ezskiros/codegen/generate.hpp"
#include "ezskiros/runtime/check_command.hpp"
#ifdef EZS_WITH_SIM
#include "ezskiros/library/run_session.hpp"
#endif

namespace {
constexpr const char* kUsage =
    "usage: ezskiros <command> [options]\n"
    "  gen    --owl FILE... --out DIR                    generate C++ headers from OWL/Turtle ontologies\n"
    "  check  --scene FILE --task FILE [--ontology F...] launch-time checks only (exit 0 clean, 1 problems, 2 bad input)\n"
    "  run    --scene FILE --task FILE [--record F] [--seed N] [--quiet]   checks, then the task in the simulation\n"
    "  demo   [--record F] [--seed N] [--quiet]            the built-in pick-and-place workcell\n"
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
  if (command == "check") {
    const ezs::runtime::CompiledOntology compiled{ezs_gen_skiros::digest_fingerprint, ezs_gen_skiros::digest,
                                                  std::size(ezs_gen_skiros::digest)};
    return ezs::runtime::check_main(args, ezs::library::registry(), compiled, EZS_DEFAULT_ONTOLOGY, std::cout, std::cerr);
  }
#ifdef EZS_WITH_SIM
  if (command == "run") return ezs::library::run_main(args, std::cout, std::cerr);
  if (command == "demo") return ezs::library::demo_main(args, std::cout, std::cerr);
#endif
  if (command == "--help" || command == "-h") {
    std::cout << kUsage;
    return 0;
  }
  std::cerr << "ezskiros: unknown command '" << command << "'\n" << kUsage;
  return 1;
}
