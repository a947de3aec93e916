// libFuzzer: a scene that passes the launch checks reaches the simulation. The input is Turtle appended to the
// demo workcell (so most inputs keep an arm and a table and add or override elements); when the checks
// report no error, the ODE world is built from it and stepped. Whatever the checks let through must simulate
// without a signal: the simulation asserts nothing a launch check could have refused.
#include <ezskiros/library/registry.hpp>
#include <ezskiros/onto/skiros_digest.hpp>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

#include "ezskiros/ontology/ontology_builder.hpp"
#include "ezskiros/ontology/turtle_reader.hpp"
#include "ezskiros/library/sim_environment.hpp"
#include "ezskiros/runtime/launch_checker.hpp"
#include "ezskiros/runtime/scene_io.hpp"

namespace {
const ezs::ontology::RdfGraph& ontology() {
  static const ezs::ontology::RdfGraph g = ezs::ontology::read_turtle(EZS_PROJECT_ONTOLOGY);
  return g;
}
const std::string& workcell() {
  static const std::string w = [] {
    std::ifstream in(std::string(EZS_DEMO_DIR) + "/workcell.turtle");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }();
  return w;
}
const std::string kTask =
    "<task name=\"t\"><skill type=\"pick\" Object=\"skiros:Product-9\" Gripper=\"rparts:GripperEffector-5\"/></task>";
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string scene = workcell() + "\n" + std::string(reinterpret_cast<const char*>(data), size);
  static const ezs::runtime::SkillRegistry skills = ezs::library::registry();
  try {
    ezs::ontology::Diagnostics diag;
    const auto scene_graph = ezs::ontology::read_turtle_text(scene, "fuzz.turtle");
    const auto model = ezs::ontology::build_model({ontology(), scene_graph}, diag);
    ezs::runtime::WorldModel world(model);
    ezs::runtime::add_scene_graph(world, scene_graph);
    const ezs::runtime::Task t = ezs::runtime::read_task_text(kTask, "fuzz.xml");
    ezs::runtime::LaunchInputs in;
    in.skills = &skills;
    in.compiled = {ezs_gen_skiros::digest_fingerprint, ezs_gen_skiros::digest, std::size(ezs_gen_skiros::digest)};
    in.loaded = &model;
    in.scene = &world;
    in.scene_file = "fuzz.turtle";
    in.task = &t;
    if (ezs::runtime::check_launch(in).has_errors()) return 0;
    const auto arms = world.of_class("http://www.inf.ufrgs.br/phi-group/ontologies/RParts.owl#ArmDevice");
    ezs::library::SimEnvironment env(world, arms.front()->id, 1);
    for (int i = 0; i < 20; ++i) env.advance();
  } catch (const ezs::ontology::InputError&) {
  }
  return 0;
}
