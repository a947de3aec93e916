// A launcher for your own skills: `int main(int argc, char** argv) { return ezs::launch<Pick, Place>(argc, argv); }`
// The skill list is a type list: every skill's description (and the list: no two skills share a name) is
// checked at compile time; at launch the same program offers `check` and `run` (with the library's
// primitives in the simulated workcell), as `ezskiros` does.
#pragma once

#include <ezskiros/library/registry.hpp>
#include <ezskiros/onto/skiros_digest.hpp>

#include <iostream>
#include <string>
#include <vector>

#include "ezskiros/library/run_session.hpp"
#include "ezskiros/runtime/check_command.hpp"

namespace ezs {

template <skill_description... Skills>
int launch(int argc, char** argv, const std::string& default_ontology = EZS_LAUNCH_DEFAULT_ONTOLOGY) {
  static_assert(check_descriptions<Skills...>(), "ezskiros: the launcher's skill list has a description error");
  runtime::SkillRegistry skills = library::registry();
  (skills.add<Skills>(), ...);
  const std::vector<std::string> args(argv + (argc > 1 ? 2 : 1), argv + argc);
  const std::string command = argc > 1 ? argv[1] : "";
  if (command == "check") {
    const runtime::CompiledOntology compiled{ezs_gen_skiros::digest_fingerprint, ezs_gen_skiros::digest,
                                            std::size(ezs_gen_skiros::digest)};
    return runtime::check_main(args, skills, compiled, default_ontology, std::cout, std::cerr);
  }
  if (command == "run") return library::run_main(args, std::cout, std::cerr, &skills);
  std::cerr << "usage: " << (argc > 0 ? argv[0] : "launcher") << " check|run --scene FILE --task FILE [options]\n";
  return 2;
}

}  // namespace ezs
