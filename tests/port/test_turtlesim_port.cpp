// The port of skiros2_examples' turtlesim example (examples_turtlesim_skills.hpp), and the trees built at start
// it needs: traced at launch once per value of each flag, built from the real values when the skill starts,
// checked with the tree rules then, and run.
#include <doctest/doctest.h>

#include <algorithm>

#include "../runtime/stub_nodes.hpp"
#include "../test_support.hpp"
#include "examples_avoid_the_turtles.hpp"
#include "examples_turtlesim_skills.hpp"
#include "ezskiros/library/compiled_ontology.hpp"
#include "ezskiros/ontology/limits.hpp"
#include "ezskiros/runtime/check_command.hpp"
#include "ezskiros/runtime/executor.hpp"
#include "ezskiros/runtime/launch_checker.hpp"

namespace ts = port::turtlesim_example;
namespace at = port::avoid_the_turtles;
using ezs::runtime::Status;

static_assert(ezs::check_descriptions<ts::KeepAlive, ts::Connect, ts::Detect, ts::SyncWM, ts::UpdateDetector,
                                      ts::Monitor, ts::Command, ts::Spawn, ts::LinearController, ts::AngularController,
                                      ts::ConnectAll, ts::AutoConnect, ts::SyncAll, ts::MonitorTurtles, ts::Synchronize,
                                      ts::SpawnRandom, ts::Move, ts::Patrol, ts::Follow, ts::Orbit>());
static_assert(
    ezs::check_descriptions<at::Setup, at::BackAndForth, at::Run, at::PoseController, at::SuperTCoordinator>());
static_assert(ezs::start_compound<ts::ConnectAll> && ezs::start_compound<ts::Patrol> &&
              ezs::static_compound<ts::Orbit> && !ezs::start_compound<ts::Orbit>);

namespace {

// A tree built at start whose flag selects a branch that leaves the child's required parameter unprovided: the
// launch trace with Careful=false finds it, the one with Careful=true does not.
struct Probe : ezs::Skill<Probe> {
  static constexpr std::string_view name = "probe";
  EZS_REQUIRED(ezs::xsd::string, Name);
  EZS_REQUIRED(ezs::xsd::int_, Times, 1);
  constexpr void description() {}
};
constexpr unsigned kSloppyLine = __LINE__ + 8;  // the child<Probe>() of the Careful=false branch
struct Inspect : ezs::Skill<Inspect> {
  static constexpr std::string_view name = "inspect";
  EZS_REQUIRED(ezs::xsd::boolean, Careful, true);
  EZS_REQUIRED(ezs::xsd::float_, Retries, 2.0);
  EZS_REQUIRED(ezs::xsd::string, Target);
  constexpr void description() {}
  ezs::any_tree expand(const ezs::StartValues& v) const {
    if (!v.flag(Careful)) return ezs::sequence(ezs::child<Probe>());
    return ezs::retry_on_fail(static_cast<int>(v.number(Retries)), ezs::child<Probe>(ezs::remap<"Name">(Target)));
  }
};
constexpr unsigned kRetryLine = __LINE__ - 3;  // the retry_on_fail call

// follow as upstream arranges it (turtlesim_skills.py): Command beside the controllers, in a ParallelFf, its
// velocities passed through the blackboard while all of them run. The port puts Command after them.
struct FollowUpstream : ezs::Skill<FollowUpstream> {
  static constexpr std::string_view name = "follow";
  EZS_REQUIRED(turtlebot::Turtle, Turtle);
  EZS_REQUIRED(turtlebot::Turtle, Target);
  EZS_OPTIONAL(ezs::xsd::float_, Gain);
  constexpr void description() {}
  ezs::any_tree expand(const ezs::StartValues& v) const {
    using namespace ezs;
    const double gain = v.number(Gain);
    return parallel_ff(child<ts::Synchronize>(),
                       parallel_ff(child<ts::LinearController>(specify<"Gain">(0.5 * gain)),
                                   child<ts::AngularController>(specify<"Gain">(gain))),
                       child<ts::Command>());
  }
};
constexpr unsigned kUpstreamCommandLine = __LINE__ - 3;  // the child<ts::Command>() call

struct Log {
  std::vector<std::string> calls;
};
Log& log() {
  static Log l;
  return l;
}
class ConnectImpl : public ezs::runtime::PrimitiveOf<ts::Connect> {
 public:
  Status execute(ezs::runtime::PrimitiveContext& c) override {
    log().calls.push_back("connect " + c[skill.Name]);
    return Status::success;
  }
};
class DetectImpl : public ezs::runtime::PrimitiveOf<ts::Detect> {
 public:
  Status execute(ezs::runtime::PrimitiveContext& c) override {
    c.params[static_cast<std::size_t>(skill.Names.ezs_index)] = "turtle1 turtle2,turtle3";
    log().calls.push_back("detect");
    return Status::success;
  }
};
class ProbeImpl : public ezs::runtime::PrimitiveOf<Probe> {
 public:
  Status execute(ezs::runtime::PrimitiveContext& c) override {
    log().calls.push_back("probe " + c[skill.Name]);
    return Status::failure;
  }
};

ezs::runtime::SkillRegistry turtles() {
  ezs::runtime::SkillRegistry r;
  r.add<ts::Detect>(true);
  r.add<ts::Connect>(true);
  r.add<ts::ConnectAll>();
  r.add<ts::AutoConnect>();
  return r;
}
ezs::runtime::SkillRegistry inspection() {
  ezs::runtime::SkillRegistry r;
  r.add<Probe>(true);
  r.add<Inspect>();
  return r;
}

struct Tree : ezs::runtime::ExecutionObserver {
  std::vector<std::string> nodes, states;
  void on_tree(const std::vector<ezs::runtime::TreeEntry>& n) override {
    for (const auto& e : n) nodes.push_back(e.path);
  }
  void on_subtree(const std::vector<ezs::runtime::TreeEntry>& n) override {
    for (const auto& e : n) nodes.push_back("+" + e.path);
  }
  void on_state(double, const std::string& path, Status s, const std::string& detail) override {
    if (s != Status::running)
      states.push_back(path + ":" + ezs::runtime::to_string(s) + (detail.empty() ? "" : " " + detail));
  }
};

struct Ran {
  ezs::runtime::Report report;
  ezs::runtime::ExecutionResult result;
  Tree tree;
};

/// Checks and runs `task_xml` in an empty world model with `skills`.
std::unique_ptr<Ran> run(const ezs::runtime::SkillRegistry& skills, const std::string& task_xml) {
  const ezs::runtime::Task task = ezs::runtime::read_task_text(task_xml, "t.xml");
  auto out = std::make_unique<Ran>();
  const auto trees = ezs::runtime::build_launch_trees(&task, skills, {}, out->report);
  ezs::runtime::check_start_trees(trees, out->report);
  ezs::ontology::OntologyModel onto;
  ezs::runtime::WorldModel world(onto);
  ezs_test::FakeEnvironment env;
  ezs::runtime::Executor executor(
      {ezs::runtime::implementation_of<ConnectImpl>(), ezs::runtime::implementation_of<DetectImpl>(),
       ezs::runtime::implementation_of<ProbeImpl>()},
      world, env, out->tree);
  log().calls.clear();
  out->result = executor.run(trees, 10);
  return out;
}

std::vector<std::string> messages(const ezs::runtime::Report& r) {
  std::vector<std::string> out;
  for (const auto& p : r.problems) out.push_back(p.code + " " + std::to_string(p.line) + " " + p.message);
  return out;
}

}  // namespace

TEST_CASE("the turtlesim records say what upstream's addParam calls say") {
  const ezs::skill_info& move = ezs::skill_info_v<ts::Move>;
  REQUIRE(move.param_count == 4);
  CHECK(move.params[0].cls == &ezs::class_node_of<turtlebot::Turtle>);
  CHECK(move.params[3].name == "Duration");
  CHECK(move.params[3].kind == ezs::param_kind::optional);
  CHECK(move.params[3].default_literal.number == 1.0);
  CHECK(ezs::is_subclass(&ezs::class_node_of<turtlebot::Turtle>, &ezs::class_node_of<cora::Robot>));
  CHECK(ezs::skill_info_v<ts::Patrol>.params[0].default_literal.boolean);
}

TEST_CASE("the whole turtlesim port passes the launch checks: each tree built at start traced and clean") {
  ezs::runtime::SkillRegistry skills;
  skills.add<port::std_lib::Wait>(true);
  skills.add<ts::KeepAlive>(true);
  skills.add<ts::Connect>(true);
  skills.add<ts::Detect>(true);
  skills.add<ts::SyncWM>(true);
  skills.add<ts::UpdateDetector>(true);
  skills.add<ts::Monitor>(true);
  skills.add<ts::Command>(true);
  skills.add<ts::Spawn>(true);
  skills.add<ts::LinearController>(true);
  skills.add<ts::AngularController>(true);
  skills.add<ts::ConnectAll>();
  skills.add<ts::AutoConnect>();
  skills.add<ts::SyncAll>();
  skills.add<ts::MonitorTurtles>();
  skills.add<ts::Synchronize>();
  skills.add<ts::SpawnRandom>();
  skills.add<ts::Move>();
  skills.add<ts::Patrol>();
  skills.add<ts::Follow>();
  skills.add<ts::Orbit>();
  skills.add<at::Setup>();
  skills.add<at::BackAndForth>();
  skills.add<at::Run>();
  skills.add<at::PoseController>(true);
  skills.add<at::SuperTCoordinator>();
  ezs::runtime::Report report;
  const auto trees = ezs::runtime::build_launch_trees(nullptr, skills, {}, report);
  ezs::runtime::check_start_trees(trees, report);
  INFO(ezs::runtime::format_text(report));
  CHECK(report.problems.empty());
  CHECK(trees.runnable);
  // A note for each skill with flags to branch on: patrol's Once.
  CHECK(report.notes == std::vector<std::string>{"compound skill 'patrol': its tree is built when it starts; 2 "
                                                 "trace(s) checked at launch, one per value of Once"});
  // Each trace is a whole tree: patrol's repeating one has the KeepAlive beside the path.
  const ezs::runtime::StartCompound* patrol = trees.start_of(&ezs::skill_info_v<ts::Patrol>);
  REQUIRE(patrol != nullptr);
  REQUIRE(patrol->traces.size() == 2);
  CHECK(patrol->traces[0].flags == std::map<std::string, bool>{{"Once", true}});
  CHECK(patrol->traces[1].tree.nodes.size() == patrol->traces[0].tree.nodes.size() + 2);
}

TEST_CASE("avoid the turtles: the task names the turtles, and the launch check holds them against the scene") {
  ezs_test::TempDir dir("turtles");
  dir.write("scene.turtle", R"(@prefix skiros: <http://rvmi.aau.dk/ontologies/skiros.owl#> .
@prefix turtlebot: <http://rvmi.aau.dk/ontologies/turtlebot.owl#> .
@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .
skiros:Scene-0 a skiros:Scene ; skiros:contain turtlebot:Nina, turtlebot:Pinta, skiros:Location-1 .
turtlebot:Nina a turtlebot:Turtle ; turtlebot:TurtleName "Nina"^^xsd:string .
turtlebot:Pinta a turtlebot:Turtle ; turtlebot:TurtleName "Pinta"^^xsd:string .
skiros:Location-1 a skiros:Location .
)");
  dir.write("task.xml", R"(<task name="patrols">
  <skill type="avoid_the_turtles_run" Nina="turtlebot:Nina" Pinta="turtlebot:Pinta" SantaMaria="skiros:Location-1"/>
</task>
)");
  ezs::runtime::LaunchOptions o;
  o.scene = dir.file("scene.turtle");
  o.task = dir.file("task.xml");
  const ezs::runtime::LoadedLaunch loaded = ezs::runtime::load_launch(o, EZS_PROJECT_ONTOLOGY);
  ezs::runtime::SkillRegistry skills;
  skills.add<at::Run>();
  skills.add<at::BackAndForth>();
  skills.add<ts::Move>();
  skills.add<ts::Synchronize>();
  skills.add<ts::MonitorTurtles>();
  skills.add<port::std_lib::Wait>(true);
  skills.add<ts::Detect>(true);
  skills.add<ts::SyncWM>(true);
  skills.add<ts::UpdateDetector>(true);
  skills.add<ts::Monitor>(true);
  skills.add<ts::Command>(true);
  ezs::runtime::LaunchInputs in;
  in.skills = &skills;
  in.compiled = ezs::library::compiled_ontology();
  in.loaded = loaded.ontology.get();
  in.scene = loaded.scene.get();
  in.scene_file = o.scene;
  in.task = &*loaded.task;
  const ezs::runtime::Report report = ezs::runtime::check_launch(in);
  INFO(ezs::runtime::format_text(report));
  std::vector<std::string> errors;
  for (const auto& p : report.problems)
    if (p.severity == ezs::runtime::Severity::error)
      errors.push_back(p.code + " " + std::to_string(p.line) + " " + p.message);
  // The simulated workcell needs an arm; turtlesim has none. The rest is the task's mistake.
  CHECK(errors == std::vector<std::string>{
                      "no-arm 0 the scene has no rparts:ArmDevice: there is no arm to run the task with",
                      "element-class 2 skill 'avoid_the_turtles_run' parameter 'SantaMaria' is skiros:Location-1, a "
                      "skiros:Location; it needs a turtlebot:Turtle"});
}

TEST_CASE("follow as upstream arranges it is rejected at launch: Command's velocities have no source") {
  ezs::runtime::SkillRegistry skills;
  skills.add<FollowUpstream>();
  skills.add<ts::Synchronize>();
  skills.add<ts::MonitorTurtles>();
  ezs::runtime::Report report;
  const auto trees = ezs::runtime::build_launch_trees(nullptr, skills, {}, report);
  ezs::runtime::check_start_trees(trees, report);
  const std::string tail =
      "' is not provided: the skill has no parameter of that name, and no remap, specify or earlier sibling "
      "provides it [docs/troubleshooting.md#unprovided-parameter]";
  const std::string line = std::to_string(kUpstreamCommandLine);
  CHECK(messages(report) ==
        std::vector<std::string>{
            "unprovided-parameter " + line + " skill 'follow': child 'command' required parameter 'Linear" + tail,
            "unprovided-parameter " + line + " skill 'follow': child 'command' required parameter 'Angular" + tail});
}

TEST_CASE("a tree built at start: one child per value, built from the values it has when it starts") {
  const auto r = run(turtles(), R"(<task name="t"><skill type="auto_connect"/></task>)");
  INFO(ezs::runtime::format_text(r->report));
  CHECK(r->report.problems.empty());
  CHECK(r->result.status == Status::success);
  // detect wrote three names into its Names output; connect_all, started after it, has them.
  CHECK(log().calls == std::vector<std::string>{"detect", "connect turtle1", "connect turtle2", "connect turtle3"});
  // The tree at launch stops at connect_all; its children are added when it is built.
  CHECK(r->tree.nodes ==
        std::vector<std::string>{"t/auto_connect@1", "t/auto_connect@1/sequence#0",
                                 "t/auto_connect@1/sequence#0/detect#1", "t/auto_connect@1/sequence#0/connect_all#2",
                                 "+t/auto_connect@1/sequence#0/connect_all#2/parallel_ff#0",
                                 "+t/auto_connect@1/sequence#0/connect_all#2/parallel_ff#0/connect#1",
                                 "+t/auto_connect@1/sequence#0/connect_all#2/parallel_ff#0/connect#2",
                                 "+t/auto_connect@1/sequence#0/connect_all#2/parallel_ff#0/connect#3"});
}

TEST_CASE("a tree built at start is traced at launch once per value of each flag it reads") {
  const auto r = run(inspection(), R"(<task name="t"><skill type="inspect" Target="x"/></task>)");
  CHECK(messages(r->report) ==
        std::vector<std::string>{"unprovided-parameter " + std::to_string(kSloppyLine) +
                                 " skill 'inspect': child 'probe' required parameter 'Name' is not provided: the "
                                 "skill has no parameter of that name, and no remap, specify or earlier sibling "
                                 "provides it (traced at launch with Careful=false) "
                                 "[docs/troubleshooting.md#unprovided-parameter]"});
  CHECK(r->report.notes ==
        std::vector<std::string>{"compound skill 'inspect': its tree is built when it starts; 2 trace(s) checked at "
                                 "launch, one per value of Careful"});
}

TEST_CASE("a tree built at start is checked when it is built: a problem the traces could not see fails the skill") {
  const auto r = run(inspection(), R"(<task name="t"><skill type="inspect" Target="x" Retries="5000"/></task>)");
  CHECK(r->result.status == Status::failure);
  CHECK(log().calls.empty());  // no child started
  CHECK(r->result.failure == "t/inspect@1: cannot start: its tree, built at start, has a problem at " +
                                 std::string(__FILE__) + ":" + std::to_string(kRetryLine) +
                                 ": compound skill 'inspect': retry_on_fail(5000, ...) needs 0..1000 retries");
}

TEST_CASE("a tree built at start runs its real values: the retries it was given, the name it remaps") {
  const auto r = run(inspection(), R"(<task name="t"><skill type="inspect" Target="x" Retries="2"/></task>)");
  CHECK(r->result.status == Status::failure);
  CHECK(log().calls == std::vector<std::string>{"probe x", "probe x", "probe x"});
}

TEST_CASE("a value a tree built at start cannot use fails the skill with expand()'s reason") {
  const auto r = run(inspection(), R"(<task name="t"><skill type="inspect" Target="x" Retries="two"/></task>)");
  CHECK(r->result.status == Status::failure);
  CHECK(r->result.failure ==
        "t/inspect@1: cannot start: expand(const StartValues&) threw: parameter 'Retries' is \"two\", not a finite "
        "number [docs/troubleshooting.md#start-tree]");
}

TEST_CASE("a list longer than limits::start_tree_nodes fails the skill before its tree is built") {
  // A task file of 16 MiB could hold millions of names: each() refuses them as it splits, before a child exists.
  std::string names;
  for (std::size_t i = 0; i <= ezs::ontology::limits::start_tree_nodes; ++i) names += "t" + std::to_string(i) + " ";
  const auto r = run(turtles(), R"(<task name="t"><skill type="connect_all" Names=")" + names + R"("/></task>)");
  CHECK(r->result.status == Status::failure);
  CHECK(log().calls.empty());
  CHECK(r->result.failure ==
        "t/connect_all@1: cannot start: expand(const StartValues&) threw: parameter 'Names' has more than 100000 "
        "values (docs/hardening.md, \"Limits\") [docs/troubleshooting.md#start-tree]");
}

// A tree of more nodes than values: each value makes two children.
struct ConnectTwice : ezs::Skill<ConnectTwice> {
  static constexpr std::string_view name = "connect_twice";
  EZS_REQUIRED(ezs::xsd::string, Names);
  constexpr void description() {}
  ezs::any_tree expand(const ezs::StartValues& v) const {
    std::vector<ezs::any_tree> connect;
    for (const std::string& turtle : v.each(Names)) {
      connect.emplace_back(ezs::child<ts::Connect>(ezs::specify<"Name">(turtle)));
      connect.emplace_back(ezs::child<ts::Connect>(ezs::specify<"Name">(turtle)));
    }
    return ezs::parallel_ff(std::move(connect));
  }
};

TEST_CASE("a tree built at start has at most limits::start_tree_nodes nodes") {
  ezs::runtime::SkillRegistry skills;
  skills.add<ts::Connect>(true);
  skills.add<ConnectTwice>();
  std::string names;
  for (std::size_t i = 0; i < ezs::ontology::limits::start_tree_nodes / 2; ++i) names += "t" + std::to_string(i) + " ";
  const auto r = run(skills, R"(<task name="t"><skill type="connect_twice" Names=")" + names + R"("/></task>)");
  CHECK(r->result.status == Status::failure);
  CHECK(log().calls.empty());
  CHECK(r->result.failure ==
        "t/connect_twice@1: cannot start: its tree, built at start, has 100001 nodes, more than 100000 "
        "(docs/hardening.md, \"Limits\") [docs/troubleshooting.md#start-tree]");
}

// Throws what is not a std::exception once its flag is false: the launch trace and the start both report it.
struct Odd : ezs::Skill<Odd> {
  static constexpr std::string_view name = "odd";
  EZS_REQUIRED(ezs::xsd::boolean, Even, true);
  constexpr void description() {}
  ezs::any_tree expand(const ezs::StartValues& v) const {
    if (!v.flag(Even)) throw 7;
    return ezs::sequence(ezs::child<ts::Connect>());
  }
};

TEST_CASE("an expand() that throws what is not a std::exception fails the trace and the skill, and nothing escapes") {
  ezs::runtime::SkillRegistry skills;
  skills.add<ts::Connect>(true);
  skills.add<Odd>();
  const auto r = run(skills, R"(<task name="t"><skill type="odd" Even="false"/></task>)");
  REQUIRE(r->report.problems.size() == 1);
  CHECK(r->report.problems[0].code == "start-tree");
  CHECK(r->report.problems[0].message ==
        "compound skill 'odd': expand(const StartValues&) threw when traced at launch with stand-in values: "
        "something that is not a std::exception (traced at launch with Even=false) "
        "[docs/troubleshooting.md#start-tree]");
  CHECK(r->result.status == Status::failure);
  CHECK(r->result.failure ==
        "t/odd@1: cannot start: expand(const StartValues&) threw something that is not a "
        "std::exception [docs/troubleshooting.md#start-tree]");
}

// A tree built at start that holds its own skill: the launch trace shows the cycle.
struct Again : ezs::Skill<Again> {
  static constexpr std::string_view name = "again";
  constexpr void description() {}
  ezs::any_tree expand(const ezs::StartValues&) const { return ezs::sequence(ezs::child<Again>()); }
};
constexpr unsigned kAgainLine = __LINE__ - 2;

TEST_CASE("a tree built at start that holds its own skill is a compound cycle at launch") {
  ezs::runtime::SkillRegistry skills;
  skills.add<Again>();
  ezs::runtime::Report report;
  const auto trees = ezs::runtime::build_launch_trees(nullptr, skills, {}, report);
  CHECK_FALSE(trees.runnable);
  CHECK(messages(report) == std::vector<std::string>{"compound-cycle " + std::to_string(kAgainLine) +
                                                     " compound skill 'again' has 'again' as a descendant of itself "
                                                     "('again' -> 'again'): its tree would never end"});
}

TEST_CASE("StartValues: each splits at spaces and commas, number and flag read text") {
  const ezs::skill_info& s = ezs::skill_info_v<ts::SpawnRandom>;
  const ts::SpawnRandom skill;
  const ezs::StartValues v(s, {"t1", " 1.5,  2.5 ", "", "x"});
  CHECK(v.each(skill.RangeX) == std::vector<std::string>{"1.5", "2.5"});
  CHECK(v.each(skill.RangeY).empty());
  CHECK_THROWS_WITH_AS(static_cast<void>(v.number(skill.RangeR)), "parameter 'RangeR' is \"x\", not a finite number",
                       std::invalid_argument);
  const ezs::StartValues traced(s, {"", "", "", ""}, true);
  CHECK(traced.each(skill.RangeY) == std::vector<std::string>{"<RangeY>"});
  CHECK(traced.number(skill.Name) == 1.0);
  // The same values give the same tree: the port's random place is drawn from a generator seeded by the name.
  const ezs::StartValues named(s, {"t1", "2.0 8.0", "2.0 8.0", "0.0 360.0"});
  const ezs::any_tree a = ezs::start_tree_of<ts::SpawnRandom>(named), b = ezs::start_tree_of<ts::SpawnRandom>(named);
  REQUIRE(a.bindings.size() == 3);
  CHECK(a.bindings[0].value.number == b.bindings[0].value.number);
  CHECK(a.bindings[0].value.number >= 2.0);
  CHECK(a.bindings[0].value.number <= 8.0);
}
