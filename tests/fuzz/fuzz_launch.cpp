// libFuzzer: the launch checker end to end. The input is a scene (Turtle, appended to the demo workcell's
// prefixes) and a task (XML), separated by the first NUL byte; the ontology is the project's.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

#include "fuzz_launch_support.hpp"

namespace {
const std::string& prefixes() {
  static const std::string p =
      "@prefix cora: <http://www.inf.ufrgs.br/phi-group/ontologies/cora.owl#> .\n"
      "@prefix rparts: <http://www.inf.ufrgs.br/phi-group/ontologies/RParts.owl#> .\n"
      "@prefix skiros: <http://rvmi.aau.dk/ontologies/skiros.owl#> .\n"
      "@prefix sumo: <http://www.inf.ufrgs.br/phi-group/ontologies/sumo.owl#> .\n"
      "@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .\n";
  return p;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const auto cut = input.find('\0');
  const std::string scene = prefixes() + input.substr(0, cut);
  const std::string task =
      cut == std::string::npos ? std::string("<task name=\"t\"><sequence/></task>") : input.substr(cut + 1);
  try {
    (void)ezs::runtime::format_json(ezs_fuzz::check_texts(scene, task).checked.report);
  } catch (const ezs::ontology::InputError&) {
  }
  return 0;
}
