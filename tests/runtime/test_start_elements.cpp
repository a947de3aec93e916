// A tree built at start that makes one child per element a parameter names (StartValues::elements): the
// elements are checked against the world model when the skill starts, before any child starts.
#include <doctest/doctest.h>

#include <ezskiros/dsl/start_values.hpp>
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

#include "ezskiros/library/compiled_ontology.hpp"
#include "ezskiros/runtime/check_command.hpp"
#include "ezskiros/runtime/executor.hpp"
#include "ezskiros/runtime/launch_checker.hpp"
#include "stub_nodes.hpp"

namespace {

std::vector<std::string> inspected;  // the objects Inspect was given, in order

struct Inspect : ezs::Skill<Inspect> {
  static constexpr std::string_view name = "inspect";
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {}
};
class InspectImpl : public ezs::runtime::PrimitiveOf<Inspect> {
 public:
  ezs::runtime::Status execute(ezs::runtime::PrimitiveContext& c) override {
    inspected.push_back(c[skill.Object]);
    return ezs::runtime::Status::success;
  }
};

constexpr unsigned kSpecifyLine = __LINE__ + 9;  // the specify<"Object"> of each child
// SkiROS2's `for o in self.params["Objects"].values: self.skill("Inspect", "", specify={"Object": o})`.
struct InspectAll : ezs::Skill<InspectAll> {
  static constexpr std::string_view name = "inspect_all";
  EZS_REQUIRED(ezs::xsd::string, Objects);
  constexpr void description() {}
  ezs::any_tree expand(const ezs::StartValues& v) const {
    std::vector<ezs::any_tree> each;
    for (const auto& object : v.elements<skiros::Product>(Objects))
      each.emplace_back(ezs::child<Inspect>(ezs::specify<"Object">(object)));
    return ezs::sequence_star(std::move(each));
  }
};

struct Result {
  ezs::runtime::Report report;
  ezs::runtime::ExecutionResult run;
};

/// Checks (the whole launch check, on the demo workcell) and runs inspect_all on `objects`, even where the
/// launch check found errors: to see what the skill does when it starts.
Result run(const std::string& objects) {
  ezs::runtime::LaunchOptions o;
  o.scene = std::string(EZS_DEMO_DIR) + "/workcell.turtle";
  const ezs::runtime::LoadedLaunch world = ezs::runtime::load_launch(o, EZS_PROJECT_ONTOLOGY);
  ezs::runtime::SkillRegistry skills;
  skills.add<Inspect>(true);
  skills.add<InspectAll>();
  const ezs::runtime::Task task = ezs::runtime::read_task_text(
      "<task name=\"t\"><skill type=\"inspect_all\" Objects=\"" + objects + "\"/></task>", "t.xml");
  Result r;
  ezs::runtime::LaunchInputs in;
  in.skills = &skills;
  in.loaded = world.ontology.get();
  in.scene = world.scene.get();
  in.scene_file = o.scene;
  in.task = &task;
  in.compiled = ezs::library::compiled_ontology();
  const ezs::runtime::CheckedLaunch checked = ezs::runtime::check_launch_trees(in);
  r.report = checked.report;
  const ezs::runtime::LaunchTrees& trees = checked.trees;
  ezs_test::FakeEnvironment env;
  ezs::runtime::ExecutionObserver observer;
  ezs::runtime::Executor executor({ezs::runtime::implementation_of<InspectImpl>()}, *world.scene, env, observer);
  inspected.clear();
  r.run = executor.run(trees, 10);
  return r;
}

}  // namespace

TEST_CASE("elements named by a parameter: one child each, given the element") {
  const Result r = run("skiros:Product-9, skiros:Product-9");
  CHECK(r.report.problems.empty());
  CHECK(r.run.status == ezs::runtime::Status::success);
  const std::string cup = "http://rvmi.aau.dk/ontologies/skiros.owl#Product-9";
  CHECK(inspected == std::vector<std::string>{cup, cup});
}

TEST_CASE("an element of the wrong class, or one not in the world model, fails the skill before any child starts") {
  const std::string at = std::string(__FILE__) + ":" + std::to_string(kSpecifyLine);
  Result r = run("skiros:Product-9 skiros:TableSpot-6");
  // At launch: the task's value, split as the tree will read it, held against the scene.
  REQUIRE(r.report.problems.size() == 1);
  CHECK(r.report.problems[0].code == "element-class");
  CHECK(r.report.problems[0].message ==
        "skill 'inspect_all' parameter 'Objects' names skiros:TableSpot-6, a skiros:TableSpot; its tree, built at "
        "start, needs a skiros:Product");
  // At start, had it run anyway: the same, before any child starts.
  CHECK(r.run.status == ezs::runtime::Status::failure);
  CHECK(inspected.empty());
  CHECK(r.run.failure == "t/inspect_all@1: cannot start: its tree, built at start, has a problem at " + at +
                             ": compound skill 'inspect_all': child 'inspect' parameter 'Object' is "
                             "skiros:TableSpot-6, a skiros:TableSpot; it needs a skiros:Product "
                             "[docs/troubleshooting.md#element-class]");
  r = run("skiros:Product-99");
  REQUIRE(r.report.problems.size() == 1);
  CHECK(r.report.problems[0].message ==
        "skill 'inspect_all' parameter 'Objects' names skiros:Product-99, which is not in the scene");
  CHECK(inspected.empty());
  CHECK(r.run.failure == "t/inspect_all@1: cannot start: its tree, built at start, has a problem at " + at +
                             ": compound skill 'inspect_all': child 'inspect' parameter 'Object' is "
                             "skiros:Product-99, which is not in the world model "
                             "[docs/troubleshooting.md#missing-element]");
}
