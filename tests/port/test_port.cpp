// The ported SkiROS2 descriptions (skiros2_std_lib's utility primitives, skiros2_examples' planning,
// follow-pose and simple-params examples; the turtlesim examples are test_turtlesim_port.cpp's) compile against
// the project ontology with every check on, their
// records say what upstream's addParam calls say, and the planning example runs: the robot bound by the skill
// manager, the camera locked while Locate runs, defaults filling what the tree leaves out.
#include <doctest/doctest.h>

#include "../runtime/launch_fixture.hpp"
#include "../runtime/stub_nodes.hpp"
#include "../test_support.hpp"
#include "examples_param_passing_skills.hpp"
#include "examples_planning_skills.hpp"
#include "ezskiros/library/compiled_ontology.hpp"
#include "ezskiros/runtime/check_command.hpp"
#include "ezskiros/runtime/executor.hpp"
#include "ezskiros/runtime/launch_checker.hpp"

namespace pe = port::planning_example;
namespace sl = port::std_lib;
using ezs::runtime::Status;

static_assert(ezs::check_descriptions<sl::Wait, sl::WmSetRelation, sl::WmSetProperties, sl::WmMoveObject,
                                      sl::WmMoveAndTransformObject, sl::Counter, pe::LocateFake, pe::DriveFake,
                                      pe::PickFake, pe::PlaceFake>());
static_assert(ezs::check_descriptions<port::follow_pose_example::FollowPose,
                                      port::simple_params_example::AsyncTrajectoryCoordinator>());

namespace {

const std::string S = "http://rvmi.aau.dk/ontologies/skiros.owl#";

template <class Skill>
const ezs::param_record& param(std::string_view name) {
  const ezs::skill_info& s = ezs::skill_info_v<Skill>;
  const int i = s.param_index(name);
  REQUIRE(i >= 0);
  return s.params[i];
}

// Implementations of the ported primitives, written as users write theirs (upstream's behaviour, on this
// project's world model).
class WaitImpl : public ezs::runtime::PrimitiveOf<sl::Wait> {
 public:
  Status on_start(ezs::runtime::PrimitiveContext& c) override {
    start_ = c.environment.time();
    return Status::running;
  }
  Status execute(ezs::runtime::PrimitiveContext& c) override {
    return c.environment.time() - start_ >= std::stod(c[skill.Duration]) ? Status::success : Status::running;
  }

 private:
  double start_ = 0;
};
class WmSetRelationImpl : public ezs::runtime::PrimitiveOf<sl::WmSetRelation> {
 public:
  Status execute(ezs::runtime::PrimitiveContext& c) override {
    if (c[skill.RelationState] == "true")
      c.relate(c[skill.Src], c[skill.Relation], c[skill.Dst]);
    else
      c.unrelate(c[skill.Src], c[skill.Relation], c[skill.Dst]);
    return Status::success;
  }
};
class WmMoveObjectImpl : public ezs::runtime::PrimitiveOf<sl::WmMoveObject> {
 public:
  Status execute(ezs::runtime::PrimitiveContext& c) override {
    const std::string& start = c[skill.StartLocation];
    const std::string& target = c[skill.TargetLocation].empty() ? start : c[skill.TargetLocation];
    const std::string state = S + "ContainerState", str = "http://www.w3.org/2001/XMLSchema#string";
    c.unrelate(start, S + "contain", c[skill.Object]);
    c.relate(target, c[skill.Relation], c[skill.Object]);
    c.set_value(start, state, {"Empty", str});
    c.set_value(target, state, {"Full", str});
    return Status::success;
  }
};

// SkiROS2's addChild(child, latch=True): probe starts only if pick_fake's post-conditions still hold, read with
// probe's own Object (a parameter of the same name) and pick_fake's Gripper (probe has none).
struct Probe : ezs::Skill<Probe> {
  static constexpr std::string_view name = "probe";
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {}
};
class ProbeImpl : public ezs::runtime::PrimitiveOf<Probe> {
 public:
  Status execute(ezs::runtime::PrimitiveContext&) override { return Status::success; }
};
constexpr unsigned kLatchLine = __LINE__ + 9;  // the ezs::latch call
struct PickAndProbe : ezs::Skill<PickAndProbe> {
  static constexpr std::string_view name = "pick_and_probe";
  EZS_REQUIRED(skiros::Product, Picked);
  EZS_REQUIRED(skiros::Product, Probed);
  EZS_REQUIRED(rparts::ArmDevice, Arm);
  constexpr void description() {}
  constexpr auto expand() const {
    return ezs::sequence(ezs::child<pe::PickFake>(ezs::remap<"Object">(Picked)),
                         ezs::latch(ezs::child<Probe>(ezs::remap<"Object">(Probed))));
  }
};
EZS_SKILL_CHECK(PickAndProbe);

std::map<std::string, ezs::runtime::PrimitiveFactory> implementations() {
  return {ezs::runtime::implementation_of<WaitImpl>(), ezs::runtime::implementation_of<WmSetRelationImpl>(),
          ezs::runtime::implementation_of<WmMoveObjectImpl>(), ezs::runtime::implementation_of<ProbeImpl>()};
}

ezs::runtime::SkillRegistry registry() {
  ezs::runtime::SkillRegistry r;
  r.add<sl::Wait>(true);
  r.add<sl::WmSetRelation>(true);
  r.add<sl::WmMoveObject>(true);
  r.add<pe::LocateFake>();
  r.add<pe::DriveFake>();
  r.add<pe::PickFake>();
  r.add<pe::PlaceFake>();
  r.add<Probe>(true);
  r.add<PickAndProbe>();
  return r;
}

// Two boxes, a starter in the first; a robot at the second with an arm, its gripper and a depth camera.
const std::string kScene = R"(@prefix cora: <http://www.inf.ufrgs.br/phi-group/ontologies/cora.owl#> .
@prefix owl: <http://www.w3.org/2002/07/owl#> .
@prefix rparts: <http://www.inf.ufrgs.br/phi-group/ontologies/RParts.owl#> .
@prefix skiros: <http://rvmi.aau.dk/ontologies/skiros.owl#> .
@prefix sumo: <http://www.inf.ufrgs.br/phi-group/ontologies/sumo.owl#> .
@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .
skiros:Scene-0 a skiros:Scene ; skiros:contain skiros:Container-1, skiros:Container-2, cora:Robot-3 .
skiros:Container-1 a skiros:Container ; skiros:ContainerState "Full"^^xsd:string ; skiros:contain skiros:Product-7 .
skiros:Container-2 a skiros:Container ; skiros:ContainerState "Empty"^^xsd:string .
cora:Robot-3 a cora:Robot ; skiros:at skiros:Container-2 ; skiros:hasA rparts:ArmDevice-4, skiros:DepthCamera-6 .
rparts:ArmDevice-4 a rparts:ArmDevice ; cora:robotPart cora:Robot-3 ; skiros:hasA rparts:GripperEffector-5 .
rparts:GripperEffector-5 a rparts:GripperEffector ; skiros:ContainerState "Empty"^^xsd:string .
skiros:DepthCamera-6 a skiros:DepthCamera ; skiros:StateProperty "Idle"^^xsd:string .
skiros:Product-7 a skiros:Product .
)";

// Drive to the starter's box, locate it, pick it, drive back, place it.
const std::string kTask = R"(<task name="fetch">
  <sequence_star>
    <skill type="drive_fake" TargetLocation="skiros:Container-1"/>
    <skill type="locate_fake" Container="skiros:Container-1" Camera="skiros:DepthCamera-6"/>
    <skill type="pick_fake" Object="skiros:Product-7" Arm="rparts:ArmDevice-4"/>
    <skill type="drive_fake" TargetLocation="skiros:Container-2"/>
    <skill type="place_fake" PlacingLocation="skiros:Container-2" Arm="rparts:ArmDevice-4"/>
  </sequence_star>
</task>
)";

struct WorldLog : ezs::runtime::ExecutionObserver {
  std::vector<std::string> changes;
  void on_world_change(double, const std::string& what) override { changes.push_back(what); }
};

struct Run {
  ezs::runtime::LoadedLaunch loaded;
  ezs::runtime::CheckedLaunch checked;
  ezs::runtime::ExecutionResult result;
  WorldLog log;
};

std::unique_ptr<Run> run(const std::string& scene, const std::string& task) {
  ezs_test::TempDir dir("port");
  dir.write("scene.turtle", scene);
  dir.write("task.xml", task);
  ezs::runtime::LaunchOptions o;
  o.scene = dir.file("scene.turtle");
  o.task = dir.file("task.xml");
  auto r = std::make_unique<Run>();
  r->loaded = ezs::runtime::load_launch(o, EZS_PROJECT_ONTOLOGY);
  static const ezs::runtime::SkillRegistry skills = registry();
  ezs::runtime::LaunchInputs in;
  in.skills = &skills;
  in.compiled = ezs::library::compiled_ontology();
  in.loaded = r->loaded.ontology.get();
  in.scene = r->loaded.scene.get();
  in.scene_file = o.scene;
  in.task = &*r->loaded.task;
  r->checked = ezs::runtime::check_launch_trees(in);
  if (r->checked.report.has_errors()) return r;
  ezs_test::FakeEnvironment env;
  ezs::runtime::Executor executor(implementations(), *r->loaded.scene, env, r->log);
  r->result = executor.run(r->checked.trees, 100);
  return r;
}

/// Runs a task in an empty world model: for skills whose effects are on their parameters, not the world.
ezs::runtime::ExecutionResult run_without_world(const ezs::runtime::SkillRegistry& skills, const std::string& task_xml,
                                                std::map<std::string, ezs::runtime::PrimitiveFactory> impls) {
  const ezs::runtime::Task task = ezs::runtime::read_task_text(task_xml, "t.xml");
  ezs::runtime::Report report;
  const auto trees = ezs::runtime::build_launch_trees(&task, skills, {}, report);
  REQUIRE(report.problems.empty());
  ezs::ontology::OntologyModel onto;
  ezs::runtime::WorldModel world(onto);
  ezs_test::FakeEnvironment env;
  WorldLog log;
  ezs::runtime::Executor executor(std::move(impls), world, env, log);
  return executor.run(trees, 10);
}

}  // namespace

TEST_CASE("a default is recorded as upstream's addParam value gives it: a literal or a term") {
  const auto& duration = param<sl::Wait>("Duration");
  CHECK(duration.kind == ezs::param_kind::required);
  CHECK(duration.has_default);
  CHECK(duration.default_literal.kind == ezs::value_kind::number);
  CHECK(duration.default_literal.number == 0.0);
  const auto& state = param<sl::WmSetRelation>("RelationState");
  CHECK(state.has_default);
  CHECK(state.default_literal.boolean);
  const auto& relation = param<sl::WmMoveObject>("Relation");
  REQUIRE(relation.default_term != nullptr);
  CHECK(relation.default_term->iri == S + "contain");
  CHECK_FALSE(param<sl::Counter>("CountTarget").has_default);  // addParam("CountTarget", int, ...): a type
}

TEST_CASE("the implicit Robot is a robot parameter, and ezs::lock adds SkiROS2's three conditions on StateProperty") {
  CHECK(param<pe::Locate>("Robot").kind == ezs::param_kind::robot);
  const ezs::skill_info& locate = ezs::skill_info_v<pe::Locate>;
  CHECK((param<pe::Locate>("Camera").options & ezs::option_lock) != 0);
  const char* expected[3] = {R"(Camera.skiros:StateProperty() == "Idle")", R"(Camera.skiros:StateProperty() != "Idle")",
                             R"(Camera.skiros:StateProperty() == "Idle")"};
  for (int k = 0; k < 3; ++k) {
    REQUIRE(locate.set_sizes[k] >= 1);
    const ezs::condition_record& c = locate.sets[k][0];
    CHECK(c.from_option);
    CHECK(ezs::condition_text(c, locate.params, locate.param_count) == expected[k]);
  }
  // The extended description keeps its base's parameters and conditions; only the name and the tree are new.
  const ezs::skill_info& fake = ezs::skill_info_v<pe::LocateFake>;
  CHECK(fake.name == "locate_fake");
  CHECK(fake.param_count == locate.param_count);
  CHECK(fake.set_sizes[0] == locate.set_sizes[0]);
}

TEST_CASE(
    "an earlier sibling's optional parameter provides a later sibling's required one, and without it nothing does") {
  using namespace port::simple_params_example;
  CHECK(
      ezs::check_tree(ezs::skill_info_v<AsyncTrajectoryCoordinator>, ezs::tree_of<AsyncTrajectoryCoordinator>().view())
          .empty());
  const auto alone = ezs::sequence(ezs::child<TrajectoryConsumer>());
  const auto problems = ezs::check_tree(ezs::skill_info_v<AsyncTrajectoryCoordinator>, ezs::view_of(alone));
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].code == "unprovided-parameter");
}

namespace {
// ParamOptions.Unspecify: the trajectory it plans is not left for the skills after it.
struct PlanAndForget : ezs::Skill<PlanAndForget> {
  static constexpr std::string_view name = "plan_and_forget";
  EZS_OPTIONAL(ezs::xsd::string, Trajectory);
  constexpr void description() { ezs::unspecify(Trajectory); }
};
class PlanAndForgetImpl : public ezs::runtime::PrimitiveOf<PlanAndForget> {
 public:
  Status execute(ezs::runtime::PrimitiveContext& c) override {
    c.params[static_cast<std::size_t>(skill.Trajectory.ezs_index)] = "0.1 0.2 0.3";
    return Status::success;
  }
};
}  // namespace

TEST_CASE("ezs::unspecify: the post-condition ~is_specified, no value for later siblings, cleared on success") {
  const ezs::skill_info& s = ezs::skill_info_v<PlanAndForget>;
  REQUIRE(s.set_sizes[2] == 1);
  CHECK(ezs::condition_text(s.sets[2][0], s.params, s.param_count) == "~is_specified(Trajectory)");
  using port::simple_params_example::AsyncTrajectoryCoordinator;
  using port::simple_params_example::TrajectoryConsumer;
  const auto t = ezs::sequence(ezs::child<PlanAndForget>(), ezs::child<TrajectoryConsumer>());
  const auto problems = ezs::check_tree(ezs::skill_info_v<AsyncTrajectoryCoordinator>, ezs::view_of(t));
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].code == "unprovided-parameter");
  // The primitive sets the parameter; the post-condition holds only because the skill manager cleared it.
  ezs::runtime::SkillRegistry skills;
  skills.add<PlanAndForget>(true);
  const auto result = run_without_world(
      skills, "<task name=\"t\">\n<sequence>\n<skill type=\"plan_and_forget\"/>\n</sequence>\n</task>\n",
      {ezs::runtime::implementation_of<PlanAndForgetImpl>()});
  CHECK(result.failure.empty());
  CHECK(result.status == Status::success);
}

namespace {
// SkiROS2's modifyDescription: an extending skill changes the kind of a base parameter.
struct DriveSomewhere : pe::Drive {
  static constexpr std::string_view name = "drive_somewhere";
  constexpr void description() {
    Drive::description();
    ezs::make_optional(TargetLocation);
  }
};
struct PickWithAnyArm : pe::Pick {
  static constexpr std::string_view name = "pick_with_any_arm";
  constexpr void description() {
    Pick::description();
    ezs::make_inferred(Arm);  // then nothing links the arm and its gripper to the object
  }
};
}  // namespace

TEST_CASE("make_optional, make_inferred: the base's parameter gets the new kind, and the rules hold it to it") {
  CHECK(param<pe::Drive>("TargetLocation").kind == ezs::param_kind::required);
  CHECK(param<DriveSomewhere>("TargetLocation").kind == ezs::param_kind::optional);
  CHECK(ezs::check_trace(ezs::skill_info_v<DriveSomewhere>).empty());
  std::vector<std::string> problems;
  for (const auto& p : ezs::check_trace(ezs::skill_info_v<PickWithAnyArm>))
    problems.push_back(p.code + ": " + p.message.substr(0, p.message.find(" [")));
  CHECK(problems == std::vector<std::string>{
                        "unlinked-inferred: skill 'pick_with_any_arm': inferred parameter 'Arm' (rparts:ArmDevice) "
                        "is not linked to a required or optional parameter by any pre-condition; it cannot be "
                        "grounded",
                        "unlinked-inferred: skill 'pick_with_any_arm': inferred parameter 'Gripper' "
                        "(rparts:GripperEffector) is not linked to a required or optional parameter by any "
                        "pre-condition; it cannot be grounded"});
}

TEST_CASE("the planning example runs: the robot bound, the camera locked while Locate runs, defaults applied") {
  const auto r = run(kScene, kTask);
  INFO(ezs::runtime::format_text(r->checked.report));
  // Clean but for what upstream's locate_fake really lacks (it only waits, so nothing establishes what Locate
  // promises: the object in the container, its position), place_fake's Object, which the initial scene does
  // not ground: the gripper holds it only after pick_fake, and pick_and_probe's reactive sequence: pick_fake
  // would be started again, and fail, if probe ran for more than the tick it starts in (sequence-restart).
  std::vector<std::string> problems;
  for (const auto& p : r->checked.report.problems) problems.push_back(p.code + " " + std::to_string(p.line));
  const unsigned post_line = ezs::skill_info_v<pe::Locate>.sets[2][1].at.line;  // after the lock's own
  CHECK(problems == std::vector<std::string>{"post-not-established " + std::to_string(post_line),
                                             "post-not-established " + std::to_string(post_line + 1),
                                             "sequence-restart " + std::to_string(kLatchLine - 1), "no-grounding 7"});
  CHECK(r->result.status == Status::success);
  CHECK(r->result.failure.empty());
  const ezs::runtime::WorldModel& w = *r->loaded.scene;
  CHECK(w.holds(S + "Container-2", S + "contain", S + "Product-7"));
  CHECK_FALSE(w.holds(S + "Container-1", S + "contain", S + "Product-7"));
  CHECK(w.holds("http://www.inf.ufrgs.br/phi-group/ontologies/cora.owl#Robot-3", S + "at", S + "Container-2"));
  // Locked for Locate, released after it; the world-model changes in the order they happened.
  const std::vector<std::string> expected = {"- cora:Robot-3 skiros:at skiros:Container-2",
                                             "+ cora:Robot-3 skiros:at skiros:Container-1",
                                             "= skiros:DepthCamera-6 skiros:StateProperty \"Busy\"",
                                             "= skiros:DepthCamera-6 skiros:StateProperty \"Idle\"",
                                             "- skiros:Container-1 skiros:contain skiros:Product-7",
                                             "+ rparts:GripperEffector-5 skiros:contain skiros:Product-7",
                                             "= skiros:Container-1 skiros:ContainerState \"Empty\"",
                                             "= rparts:GripperEffector-5 skiros:ContainerState \"Full\"",
                                             "- cora:Robot-3 skiros:at skiros:Container-1",
                                             "+ cora:Robot-3 skiros:at skiros:Container-2",
                                             "- rparts:GripperEffector-5 skiros:contain skiros:Product-7",
                                             "+ skiros:Container-2 skiros:contain skiros:Product-7",
                                             "= rparts:GripperEffector-5 skiros:ContainerState \"Empty\"",
                                             "= skiros:Container-2 skiros:ContainerState \"Full\""};
  CHECK(r->log.changes == expected);
}

TEST_CASE("a locked camera stops a second skill that locks it while the first runs") {
  const auto r = run(kScene, R"(<task name="twice">
  <parallel_ff>
    <skill type="locate_fake" Container="skiros:Container-2" Camera="skiros:DepthCamera-6"/>
    <skill type="locate_fake" Container="skiros:Container-2" Camera="skiros:DepthCamera-6"/>
  </parallel_ff>
</task>
)");
  CHECK_FALSE(r->checked.report.has_errors());
  CHECK(r->result.status == Status::failure);
  const unsigned lock_line = ezs::skill_info_v<pe::Locate>.sets[0][0].at.line;  // the ezs::lock(Camera) line
  CHECK(r->result.failure == R"(twice/parallel_ff@2/locate_fake@4: cannot start: pre-condition )"
                             R"(Camera.skiros:StateProperty() == "Idle" (line )" +
                                 std::to_string(lock_line) + ") does not hold");
  // The first one's lock was released when parallel_ff preempted it.
  const auto* camera = r->loaded.scene->find(S + "DepthCamera-6");
  REQUIRE(camera != nullptr);
  CHECK(r->loaded.scene->values(*camera, S + "StateProperty").front()->value.lexical == "Idle");
}

TEST_CASE("the robot parameter needs one robot in the world model: none or two are named") {
  std::string no_robot = kScene;
  no_robot.replace(no_robot.find("cora:Robot-3 a cora:Robot ;"), 27, "cora:Robot-3 a sumo:Device ;");
  no_robot.replace(no_robot.find("cora:robotPart cora:Robot-3 ; "), 30, "");
  const auto none = run(no_robot, kTask);
  INFO(ezs::runtime::format_text(none->checked.report));
  // At launch a warning, as for an inferred parameter without a grounding; when the skill starts, a failure.
  std::vector<std::string> warned;
  for (const auto& p : none->checked.report.problems)
    if (p.code == "no-grounding") warned.push_back(std::to_string(p.line) + ": " + p.message);
  REQUIRE(warned.size() == 5);  // one per skill of the task
  CHECK(
      warned[0] ==
      "3: skill 'drive_fake': robot parameter 'Robot': the world model has no sumo:Agent for the skill manager to run");
  CHECK(none->result.status == Status::failure);
  CHECK(none->result.failure ==
        "fetch/sequence_star@2/drive_fake@3: cannot start: robot parameter 'Robot': the "
        "world model has no sumo:Agent for the skill manager to run");
  const auto two = run(kScene + "cora:Robot-8 a cora:Robot .\n", kTask);
  CHECK(two->result.status == Status::failure);
  CHECK(two->result.failure.find("robot parameter 'Robot': the world model has 2 elements of class sumo:Agent "
                                 "(cora:Robot-3, cora:Robot-8), and the skill manager runs one robot") !=
        std::string::npos);
}

TEST_CASE("ezs::latch: the previous sibling's post-conditions are checked before the child starts") {
  const ezs::any_tree t = ezs::tree_of<PickAndProbe>();
  REQUIRE(t.nodes.size() == 3);
  CHECK_FALSE(t.nodes[1].latched);
  CHECK(t.nodes[2].latched);
  CHECK(t.nodes[2].at.line == kLatchLine);
  std::string scene = kScene;  // the robot at the object's container, a second object elsewhere
  scene.replace(scene.find("skiros:at skiros:Container-2"), 28, "skiros:at skiros:Container-1");
  scene += "skiros:Product-8 a skiros:Product .\nskiros:Container-2 skiros:contain skiros:Product-8 .\n";
  const std::string task = R"(<task name="t">
  <skill type="pick_and_probe" Picked="skiros:Product-7" Probed="skiros:Product-7" Arm="rparts:ArmDevice-4"/>
</task>
)";
  // Probe is given the object pick_fake put in the gripper: the latched conditions hold.
  {
    auto r = run(scene, task);
    REQUIRE_FALSE(r->checked.report.has_errors());
    CHECK(r->result.failure.empty());
    CHECK(r->result.status == Status::success);
  }
  // Another object: the gripper does not hold it, so probe does not start. Its own Object reads the condition.
  std::string other = task;
  other.replace(other.find("Probed=\"skiros:Product-7\""), 25, "Probed=\"skiros:Product-8\"");
  auto r = run(scene, other);
  REQUIRE_FALSE(r->checked.report.has_errors());
  CHECK(r->result.status == Status::failure);
  const unsigned post_line = ezs::skill_info_v<pe::Pick>.sets[2][1].at.line;  // Gripper.contain(Object)
  CHECK(r->result.failure ==
        "t/pick_and_probe@2/sequence#0/probe#2: cannot start: latched post-condition "
        "Gripper.skiros:contain(Object) (line " +
            std::to_string(post_line) + ") of 'pick_fake' does not hold");
}

namespace {
// A latch the compiler cannot see: the processor comes from configuration.
constexpr unsigned kConfiguredLatchLine = __LINE__ + 7;
struct ConfiguredLatch : ezs::Skill<ConfiguredLatch> {
  static constexpr std::string_view name = "configured_latch";
  constexpr void description() {}
  ezs::any_tree expand(const ezs::LaunchConfig& c) const {
    auto first = ezs::child<sl::Wait>(ezs::specify<"Duration">(1.0));
    if (c.get("processor", "sequence") == "parallel_ff")
      return ezs::parallel_ff(first, ezs::latch(ezs::child<sl::Wait>()));
    return ezs::sequence(first, ezs::latch(ezs::child<sl::Wait>()));
  }
};
}  // namespace

TEST_CASE("latch: a latch outside a sequence in a tree built at launch is a launch error naming its line") {
  ezs::runtime::SkillRegistry skills;
  skills.add<sl::Wait>(true);
  skills.add<ConfiguredLatch>();
  ezs::runtime::Report fine;
  CHECK(ezs::runtime::build_launch_trees(nullptr, skills, {}, fine).runnable);
  CHECK(fine.problems.empty());
  ezs::runtime::Report report;
  const auto trees = ezs::runtime::build_launch_trees(nullptr, skills, {{"processor", "parallel_ff"}}, report);
  CHECK_FALSE(trees.runnable);
  REQUIRE(report.problems.size() == 1);
  CHECK(report.problems[0].code == "latch");
  CHECK(report.problems[0].line == static_cast<int>(kConfiguredLatchLine));
  CHECK(report.problems[0].message ==
        "compound skill 'configured_latch': ezs::latch(wait) needs a skill just before it in a sequence");
}

namespace {
// SkiROS2's BbUnsetParam: what the generator produced is forgotten before the second note.
std::vector<std::string> noted;
struct Note : ezs::Skill<Note> {
  static constexpr std::string_view name = "note";
  EZS_OPTIONAL(ezs::xsd::string, Trajectory);
  constexpr void description() {}
};
class NoteImpl : public ezs::runtime::PrimitiveOf<Note> {
 public:
  Status execute(ezs::runtime::PrimitiveContext& c) override {
    noted.push_back(c[skill.Trajectory]);
    return Status::success;
  }
};
class GeneratorImpl : public ezs::runtime::PrimitiveOf<port::simple_params_example::TrajectoryGenerator> {
 public:
  Status execute(ezs::runtime::PrimitiveContext& c) override {
    c.params[static_cast<std::size_t>(skill.Trajectory.ezs_index)] = "0.1 0.2 0.3";
    return Status::success;
  }
};
// A skill that takes nothing and produces nothing: a first child of a selector before an unset.
struct Idle : ezs::Skill<Idle> {
  static constexpr std::string_view name = "idle";
  constexpr void description() {}
};
struct NoteTwice : ezs::Skill<NoteTwice> {
  static constexpr std::string_view name = "note_twice";
  constexpr void description() {}
  constexpr auto expand() const {
    return ezs::sequence(ezs::child<port::simple_params_example::TrajectoryGenerator>(), ezs::child<Note>(),
                         ezs::unset<"Trajectory">(), ezs::child<Note>());
  }
};
EZS_SKILL_CHECK(NoteTwice);
}  // namespace

TEST_CASE("ezs::unset: the children after it do not get what earlier children produced under the key") {
  using port::simple_params_example::AsyncTrajectoryCoordinator;
  using port::simple_params_example::TrajectoryConsumer;
  using port::simple_params_example::TrajectoryGenerator;
  const ezs::skill_info& parent = ezs::skill_info_v<AsyncTrajectoryCoordinator>;
  // The rules: after the unset, the consumer's Trajectory is not provided; before it, it is.
  const auto forgotten =
      ezs::sequence(ezs::child<TrajectoryGenerator>(), ezs::unset<"Trajectory">(), ezs::child<TrajectoryConsumer>());
  const auto problems = ezs::check_tree(parent, ezs::view_of(forgotten));
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].code == "unprovided-parameter");
  const auto kept =
      ezs::sequence(ezs::child<TrajectoryGenerator>(), ezs::child<TrajectoryConsumer>(), ezs::unset<"Trajectory">());
  CHECK(ezs::check_tree(parent, ezs::view_of(kept)).empty());
  // A generator after the unset provides it again.
  const auto again = ezs::sequence(ezs::child<TrajectoryGenerator>(), ezs::unset<"Trajectory">(),
                                   ezs::child<TrajectoryGenerator>(), ezs::child<TrajectoryConsumer>());
  CHECK(ezs::check_tree(parent, ezs::view_of(again)).empty());
  // An unset that has run whenever its sibling succeeded forgets (a nested sequence, a retry); one that may not
  // have run (under a selector, a no_fail or a parallel_fs) forgets nothing for certain, and
  // the rule reports only what is certain.
  const auto nested =
      ezs::sequence(ezs::child<TrajectoryGenerator>(), ezs::sequence(ezs::child<Idle>(), ezs::unset<"Trajectory">()),
                    ezs::child<TrajectoryConsumer>());
  const auto nested_problems = ezs::check_tree(parent, ezs::view_of(nested));
  REQUIRE(nested_problems.size() == 1);
  CHECK(nested_problems[0].code == "unprovided-parameter");
  const auto retried =
      ezs::sequence(ezs::child<TrajectoryGenerator>(), ezs::retry_on_fail(2, ezs::unset<"Trajectory">()),
                    ezs::child<TrajectoryConsumer>());
  CHECK(ezs::check_tree(parent, ezs::view_of(retried)).size() == 1);
  const auto maybe =
      ezs::sequence(ezs::child<TrajectoryGenerator>(), ezs::selector(ezs::child<Idle>(), ezs::unset<"Trajectory">()),
                    ezs::child<TrajectoryConsumer>());
  CHECK(ezs::check_tree(parent, ezs::view_of(maybe)).empty());
  const auto tolerated = ezs::sequence(ezs::child<TrajectoryGenerator>(),
                                       ezs::no_fail(ezs::sequence(ezs::child<Idle>(), ezs::unset<"Trajectory">())),
                                       ezs::child<TrajectoryConsumer>());
  CHECK(ezs::check_tree(parent, ezs::view_of(tolerated)).empty());
  const auto raced =
      ezs::sequence(ezs::child<TrajectoryGenerator>(), ezs::parallel_fs(ezs::child<Idle>(), ezs::unset<"Trajectory">()),
                    ezs::child<TrajectoryConsumer>());
  CHECK(ezs::check_tree(parent, ezs::view_of(raced)).empty());
  // The executor: the first note gets the generator's value, the second nothing.
  ezs::runtime::SkillRegistry skills;
  skills.add<TrajectoryGenerator>(true);
  skills.add<Note>(true);
  skills.add<NoteTwice>();
  noted.clear();
  const auto result = run_without_world(
      skills, "<task name=\"t\">\n<skill type=\"note_twice\"/>\n</task>\n",
      {ezs::runtime::implementation_of<GeneratorImpl>(), ezs::runtime::implementation_of<NoteImpl>()});
  CHECK(result.failure.empty());
  CHECK(noted == std::vector<std::string>{"0.1 0.2 0.3", ""});
}

TEST_CASE("unset-key: an unset of a key no earlier child has is reported with the closest one") {
  using port::simple_params_example::AsyncTrajectoryCoordinator;
  using port::simple_params_example::TrajectoryGenerator;
  const unsigned line = __LINE__ + 1;
  const auto t = ezs::sequence(ezs::child<TrajectoryGenerator>(), ezs::unset<"Trajectroy">());
  const auto problems = ezs::check_tree(ezs::skill_info_v<AsyncTrajectoryCoordinator>, ezs::view_of(t));
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].code == "unset-key");
  CHECK(problems[0].line == line);
  CHECK(problems[0].message ==
        "skill 'async_trajectory_coordinator': unset<\"Trajectroy\"> names no parameter of an earlier child (did you "
        "mean 'Trajectory' of child 'async_trajectory_generator'?); nothing was set under that key "
        "[docs/troubleshooting.md#unset-key]");
  // A key only a later child has was never set when the unset runs.
  const auto early = ezs::sequence(ezs::unset<"Trajectory">(), ezs::child<TrajectoryGenerator>());
  const auto first = ezs::check_tree(ezs::skill_info_v<AsyncTrajectoryCoordinator>, ezs::view_of(early));
  REQUIRE(first.size() == 1);
  CHECK(first[0].message ==
        "skill 'async_trajectory_coordinator': unset<\"Trajectory\"> names no parameter of an earlier child; "
        "nothing was set under that key [docs/troubleshooting.md#unset-key]");
}
