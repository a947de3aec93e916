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
#ifdef EZS_WITH_VIEWER
#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/viewer/view_command.hpp"
#endif

namespace {
constexpr const char* kUsage =
    "usage: ezskiros <command> [options]\n"
    "  gen    --owl FILE... --out DIR                    generate C++ headers from OWL/Turtle ontologies\n"
    "  check  --scene FILE --task FILE [--ontology F...] launch-time checks only (exit 0 clean, 1 problems, 2 bad "
    "input)\n"
    "  run    --scene FILE --task FILE [--record F] [--seed N] [--quiet]   checks, then the task in the simulation\n"
    "  demo   [--record F] [--seed N] [--quiet]            the built-in pick-and-place workcell, recorded\n"
    "  view   RECORD [--out FILE.html]                     the replay page of a recorded run (3D, tree, world model)\n"
    "  plot   RECORD [--out-dir DIR]                       PNG plots of a recorded run (joints, planning time)\n"
    "Run 'ezskiros <command> --help' for a command's options.\n";

// The demo's replay page, next to its record.
[[maybe_unused]] void write_page(const std::string& record) {
#ifdef EZS_WITH_VIEWER
  const std::string html = ezs::viewer::default_html_path(record);
  try {
    ezs::viewer::write_view(record, html);
    std::cout << "viewer written to " << html << " (open it in a browser)\n";
  } catch (const ezs::ontology::InputError& e) {
    std::cerr << e.what() << "\n";
  }
#else
  (void)record;
#endif
}
}  // namespace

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
    return ezs::runtime::check_main(args, ezs::library::registry(), compiled, EZS_DEFAULT_ONTOLOGY, std::cout,
                                    std::cerr);
  }
#ifdef EZS_WITH_SIM
  if (command == "run") return ezs::library::run_main(args, std::cout, std::cerr);
  if (command == "demo") return ezs::library::demo_main(args, std::cout, std::cerr, write_page);
#endif
#ifdef EZS_WITH_VIEWER
  if (command == "view") return ezs::viewer::view_main(args, std::cout, std::cerr);
  if (command == "plot") return ezs::viewer::plot_main(args, std::cout, std::cerr);
#else
  if (command == "view" || command == "plot") {
    std::cerr << "ezskiros " << command
              << ": this ezskiros was built without the viewer (node and npm were not found)\n";
    return 2;
  }
#endif
  if (command == "--help" || command == "-h") {
    std::cout << kUsage;
    return 0;
  }
  std::cerr << "ezskiros: unknown command '" << command << "'\n" << kUsage;
  return 1;
}
