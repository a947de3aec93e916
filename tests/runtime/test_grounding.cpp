// Grounding the library's pick in the demo workcell: every inferred parameter found, deterministically; and
// the condition that made it fail when the scene lacks something.
#include <doctest/doctest.h>

#include "ezskiros/ontology/turtle_reader.hpp"
#include "ezskiros/runtime/grounding.hpp"
#include "ezskiros/runtime/scene_io.hpp"
#include "launch_fixture.hpp"

using namespace ezs::runtime;

namespace {
const std::string S = "http://rvmi.aau.dk/ontologies/skiros.owl#";
const std::string R = "http://www.inf.ufrgs.br/phi-group/ontologies/RParts.owl#";

struct Grounded {
  ezs::ontology::OntologyModel onto;
  std::unique_ptr<WorldModel> world;
  explicit Grounded(const std::string& scene_text) {
    ezs_test::TempDir dir("ground");
    dir.write("s.turtle", scene_text);
    LaunchOptions o;
    o.scene = dir.file("s.turtle");
    auto l = load_launch(o, EZS_PROJECT_ONTOLOGY);
    onto = std::move(*l.ontology);
    world = std::make_unique<WorldModel>(onto);
    add_scene_graph(*world, ezs::ontology::read_turtle(o.scene));
  }
};

Binding pick_binding(const ezs::skill_info& pick) {
  Binding b(pick.param_count);
  b[static_cast<std::size_t>(pick.param_index("Object"))] = S + "Product-9";
  b[static_cast<std::size_t>(pick.param_index("Gripper"))] = R + "GripperEffector-5";
  return b;
}
}  // namespace

TEST_CASE("pick grounds every inferred parameter from Object and Gripper") {
  Grounded g(ezs_test::demo_scene());
  const auto& pick = ezs::skill_info_v<ezs::library::Pick>;
  const GroundingResult r = ground(pick, *g.world, pick_binding(pick));
  REQUIRE(r.ok);
  auto value = [&](const char* name) {
    return g.world->curie(r.binding[static_cast<std::size_t>(pick.param_index(name))]);
  };
  CHECK(value("Robot") == "cora:Robot-2");
  CHECK(value("Arm") == "rparts:ArmDevice-3");
  CHECK(value("StartPose") == "skiros:TransformationPose-4");
  CHECK(value("Workstation") == "skiros:Workstation-1");
  CHECK(value("ObjectLocation") == "skiros:TableSpot-6");
  CHECK(value("GraspPose") == "skiros:GraspingPose-12");
  CHECK(value("ApproachPose") == "skiros:ApproachPose-13");
}

TEST_CASE("grounding is deterministic: of two candidates, the first by id") {
  Grounded g(ezs_test::replaced(ezs_test::demo_scene(), "skiros:hasA skiros:GraspingPose-12, skiros:ApproachPose-13",
                                "skiros:hasA skiros:GraspingPose-12, skiros:ApproachPose-13, skiros:ApproachPose-11"));
  const auto& pick = ezs::skill_info_v<ezs::library::Pick>;
  for (int i = 0; i < 3; ++i) {
    const GroundingResult r = ground(pick, *g.world, pick_binding(pick));
    REQUIRE(r.ok);
    CHECK(r.binding[static_cast<std::size_t>(pick.param_index("ApproachPose"))] == S + "ApproachPose-11");
  }
}

TEST_CASE("a failed grounding names the parameter and the pre-condition") {
  Grounded g(
      ezs_test::replaced(ezs_test::demo_scene(), "skiros:contain skiros:Product-9 .", "skiros:Reachable true ."));
  const auto& pick = ezs::skill_info_v<ezs::library::Pick>;
  const GroundingResult r = ground(pick, *g.world, pick_binding(pick));
  CHECK_FALSE(r.ok);
  CHECK(pick.params[r.failed_param].name == "ObjectLocation");
  CHECK(r.message.rfind("no skiros:Location for inferred parameter 'ObjectLocation' satisfies "
                        "ObjectLocation.skiros:contain(Object) (line ",
                        0) == 0);
}

TEST_CASE("a pre-condition over bound parameters that does not hold stops grounding first") {
  Grounded g(
      ezs_test::replaced(ezs_test::demo_scene(), "skiros:ContainerState \"Empty\"", "skiros:ContainerState \"Full\""));
  const auto& pick = ezs::skill_info_v<ezs::library::Pick>;
  const GroundingResult r = ground(pick, *g.world, pick_binding(pick));
  CHECK_FALSE(r.ok);
  CHECK(r.message.rfind("pre-condition Gripper.skiros:ContainerState() == \"Empty\" (line ", 0) == 0);
  CHECK(ground(pick, *g.world, pick_binding(pick), /*state_conditions=*/false).ok);
}
