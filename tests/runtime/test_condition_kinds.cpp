// SkiROS2's remaining condition kinds as the executor evaluates them: abstract relations (between the classes of
// two elements, asked of the ontology) and generate (the skill creates the element), with wm_add_element, the
// library primitive that generates.
#include <doctest/doctest.h>

#include <ezskiros/ezskiros.hpp>
#include <ezskiros/library/primitives.hpp>
#include <ezskiros/library/world_model_primitives.hpp>
#include <ezskiros/onto/skiros.hpp>

#include "ezskiros/runtime/check_command.hpp"
#include "ezskiros/runtime/condition_eval.hpp"
#include "ezskiros/runtime/executor.hpp"
#include "ezskiros/runtime/launch_trees.hpp"
#include "stub_nodes.hpp"

namespace {

const std::string kSkiros = "http://rvmi.aau.dk/ontologies/skiros.owl#";

struct Equip : ezs::Skill<Equip> {
  static constexpr std::string_view name = "equip";
  EZS_REQUIRED(cora::Robot, Robot);
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::TransformationPose, Pose);
  constexpr void description() {
    pre += ezs::abstract_relation<skiros::hasA>(Robot, Gripper);  // cora:Robot ⊑ skiros:hasA some sumo:Device
    pre += ezs::abstract_relation<skiros::hasA>(Gripper, Pose);   // no class of a gripper's says so
    pre += ~ezs::abstract_relation<skiros::hasA>(Gripper, Pose);
  }
};

// Claims to generate its element but creates nothing.
struct Conjure : ezs::Skill<Conjure> {
  static constexpr std::string_view name = "conjure";
  EZS_OPTIONAL(skiros::Product, Element);
  constexpr void description() { post += ezs::generate(Element); }
};
class ConjureImpl : public ezs::runtime::PrimitiveOf<Conjure> {
 public:
  ezs::runtime::Status execute(ezs::runtime::PrimitiveContext&) override { return ezs::runtime::Status::success; }
};

// A required parameter cannot be generated (no EZS_SKILL_CHECK: the compiler would refuse it).
constexpr unsigned kSpawnLine = __LINE__ + 4;
struct Spawn : ezs::Skill<Spawn> {
  static constexpr std::string_view name = "spawn";
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() { post += ezs::generate(Object); }
};

struct WorldLog : ezs_test::StateLog {
  std::vector<std::string> changes;
  void on_world_change(double, const std::string& what) override { changes.push_back(what); }
};

ezs::runtime::LoadedLaunch demo_world() {
  ezs::runtime::LaunchOptions o;
  o.scene = std::string(EZS_DEMO_DIR) + "/workcell.turtle";
  return ezs::runtime::load_launch(o, EZS_PROJECT_ONTOLOGY);
}

struct Ran {
  ezs::runtime::ExecutionResult result;
  WorldLog log;
};
Ran run(ezs::runtime::WorldModel& world, const std::string& skill_xml) {
  ezs::runtime::SkillRegistry registry;
  registry.add<ezs::library::WmAddElement>(/*implemented=*/true);
  registry.add<Conjure>(/*implemented=*/true);
  const ezs::runtime::Task task =
      ezs::runtime::read_task_text("<task name=\"t\">\n" + skill_xml + "\n</task>\n", "t.xml");
  ezs::runtime::Report report;
  const auto trees = ezs::runtime::build_launch_trees(&task, registry, {}, report);
  REQUIRE(report.problems.empty());
  auto implementations = ezs::library::world_model_primitives();
  implementations["conjure"] = [] { return std::make_unique<ConjureImpl>(); };
  ezs_test::FakeEnvironment env;
  Ran r;
  ezs::runtime::Executor executor(implementations, world, env, r.log);
  r.result = executor.run(trees);
  return r;
}

}  // namespace

TEST_CASE("an abstract relation asks the ontology about the elements' classes, not the scene") {
  auto loaded = demo_world();
  const ezs::runtime::WorldModel& world = *loaded.scene;
  const ezs::skill_info& equip = ezs::skill_info_v<Equip>;
  const ezs::runtime::Binding binding{world.expand("cora:Robot-2"), world.expand("rparts:GripperEffector-5"),
                                      world.expand("skiros:TransformationPose-4")};
  // The scene has no cora:Robot-2 skiros:hasA rparts:GripperEffector-5; the ontology says a robot has a device.
  CHECK_FALSE(world.holds(binding[0], kSkiros + "hasA", binding[1]));
  CHECK(ezs::runtime::evaluate(world, equip.sets[0], 0, binding) == ezs::runtime::Truth::yes);
  CHECK(ezs::runtime::evaluate(world, equip.sets[0], 1, binding) == ezs::runtime::Truth::no);
  CHECK(ezs::runtime::evaluate(world, equip.sets[0], 2, binding) == ezs::runtime::Truth::yes);
  // Unbound: nothing to ask about yet.
  const ezs::runtime::Binding unbound{binding[0], "", binding[2]};
  CHECK(ezs::runtime::evaluate(world, equip.sets[0], 0, unbound) == ezs::runtime::Truth::unknown);
  CHECK(ezs::condition_text(equip.sets[0][0], equip.params, equip.param_count) ==
        "abstract_relation<skiros:hasA>(Robot, Gripper)");
  CHECK(ezs::condition_text(equip.sets[0][2], equip.params, equip.param_count) ==
        "~abstract_relation<skiros:hasA>(Gripper, Pose)");
  // The same through the ontology's own question, both ways round the subsumption SkiROS2 allows.
  const auto& onto = world.ontology();
  const std::string robot = "http://www.inf.ufrgs.br/phi-group/ontologies/cora.owl#Robot";
  const std::string gripper = "http://www.inf.ufrgs.br/phi-group/ontologies/RParts.owl#GripperEffector";
  CHECK(onto.relates_classes(robot, kSkiros + "hasA", gripper));
  CHECK(onto.relates_classes(robot, kSkiros + "spatiallyRelated", gripper));  // hasA ⊑ spatiallyRelated
  CHECK_FALSE(onto.relates_classes(robot, kSkiros + "contain", gripper));
  CHECK(onto.relates_classes(kSkiros + "Product", kSkiros + "hasA", kSkiros + "GraspingPose"));  // allValuesFrom
  CHECK_FALSE(onto.relates_classes(gripper, kSkiros + "hasA", kSkiros + "TransformationPose"));
}

TEST_CASE("generate: wm_add_element creates the element in its container and binds it, the post-conditions hold") {
  auto loaded = demo_world();
  ezs::runtime::WorldModel& world = *loaded.scene;
  const std::size_t before = world.of_class(kSkiros + "Product").size();
  const Ran r = run(world, "<skill type=\"wm_add_element\" Container=\"skiros:TableSpot-7\" Type=\"skiros:Product\"/>");
  CHECK(r.result.status == ezs::runtime::Status::success);
  CHECK(r.result.failure.empty());
  const auto products = world.of_class(kSkiros + "Product");
  REQUIRE(products.size() == before + 1);
  CHECK(r.log.changes == std::vector<std::string>{"+ skiros:Product-14 a skiros:Product",
                                                  "+ skiros:TableSpot-7 skiros:contain skiros:Product-14"});
  CHECK(world.holds(world.expand("skiros:TableSpot-7"), kSkiros + "contain", world.expand("skiros:Product-14")));
}

TEST_CASE("generate: a type outside the element's class, an element already given, and nothing created fail") {
  auto loaded = demo_world();
  ezs::runtime::WorldModel& world = *loaded.scene;
  const Ran wrong =
      run(world, "<skill type=\"wm_add_element\" Container=\"skiros:TableSpot-7\" Type=\"skiros:TableSpot\"/>");
  CHECK(wrong.result.status == ezs::runtime::Status::failure);
  CHECK(wrong.result.failure ==
        "t/wm_add_element@2: skiros:TableSpot is not a subclass of skiros:Manipulatable, Element's class");
  const Ran given = run(world,
                        "<skill type=\"wm_add_element\" Container=\"skiros:TableSpot-7\" Type=\"skiros:Product\" "
                        "Element=\"skiros:Product-9\"/>");
  CHECK(given.result.failure ==
        "t/wm_add_element@2: Element is already bound to skiros:Product-9; wm_add_element adds a new one");
  const Ran none = run(world, "<skill type=\"conjure\"/>");
  CHECK(none.result.status == ezs::runtime::Status::failure);
  CHECK(none.result.failure == "t/conjure@2: post-condition generate(Element) does not hold after success");
  CHECK(given.log.changes.empty());
}

TEST_CASE("generate-not-optional at launch: the same rule the compiler runs, with the condition's line") {
  const auto problems = ezs::check_trace(ezs::skill_info_v<Spawn>);
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].code == "generate-not-optional");
  CHECK(problems[0].line == kSpawnLine);
  CHECK(problems[0].message ==
        "skill 'spawn': post-condition generate(Object) generates required parameter 'Object', an element that "
        "exists before the skill starts; declare it EZS_OPTIONAL [docs/troubleshooting.md#generate-not-optional]");
}
