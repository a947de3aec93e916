// libFuzzer: the launch checker end to end. The input is a scene (Turtle, appended to the demo workcell's
// prefixes) and a task (XML), separated by the first NUL byte; the ontology is the project's.
#include <ezskiros/library/registry.hpp>
#include <ezskiros/onto/skiros_digest.hpp>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

#include "ezskiros/ontology/ontology_builder.hpp"
#include "ezskiros/ontology/turtle_reader.hpp"
#include "ezskiros/runtime/launch_checker.hpp"
#include "ezskiros/runtime/scene_io.hpp"

namespace {
const ezs::ontology::RdfGraph& ontology() {
  static const ezs::ontology::RdfGraph g = ezs::ontology::read_turtle(EZS_PROJECT_ONTOLOGY);
  return g;
}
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
  const std::string task = cut == std::string::npos ? std::string("<task name=\"t\"><sequence/></task>") : input.substr(cut + 1);
  static const ezs::runtime::SkillRegistry skills = ezs::library::registry();
  try {
    ezs::ontology::Diagnostics diag;
    const auto scene_graph = ezs::ontology::read_turtle_text(scene, "fuzz.turtle");
    const auto model = ezs::ontology::build_model({ontology(), scene_graph}, diag);
    ezs::runtime::WorldModel world(model);
    ezs::runtime::add_scene_graph(world, scene_graph);
    const ezs::runtime::Task t = ezs::runtime::read_task_text(task, "fuzz.xml");
    ezs::runtime::LaunchInputs in;
    in.skills = &skills;
    in.compiled = {ezs_gen_skiros::digest_fingerprint, ezs_gen_skiros::digest, std::size(ezs_gen_skiros::digest)};
    in.loaded = &model;
    in.scene = &world;
    in.scene_file = "fuzz.turtle";
    in.task = &t;
    const auto report = ezs::runtime::check_launch(in);
    (void)ezs::runtime::format_json(report);
  } catch (const ezs::ontology::InputError&) {
  }
  return 0;
}
