// The executor runs the trees the launch built and checked (launch_trees.hpp): the same nodes, the same
// bindings, values from the configuration owned by the tree; what cannot run fails before the first tick.
#include <doctest/doctest.h>

#include <ezskiros/dsl/launch_tree.hpp>
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

#include "ezskiros/runtime/check_command.hpp"
#include "ezskiros/runtime/executor.hpp"
#include "ezskiros/runtime/launch_checker.hpp"
#include "ezskiros/runtime/sequence_restarts.hpp"
#include "stub_nodes.hpp"
#include "take_skill.hpp"

namespace {

using ezs_test::kTakePreLine;
using ezs_test::Take;

std::vector<std::string> said;  // what Say was asked to say, in order

struct Say : ezs::Skill<Say> {
  static constexpr std::string_view name = "say";
  EZS_REQUIRED(ezs::xsd::string, Text);
  constexpr void description() {}
};

class SayImpl : public ezs::runtime::Primitive {
 public:
  ezs::runtime::Status execute(ezs::runtime::PrimitiveContext& c) override {
    said.push_back(c.param("Text"));
    return ezs::runtime::Status::success;
  }
};

std::vector<std::string> calls;  // what Wait's implementation was called with, in order

struct Wait : ezs::Skill<Wait> {
  static constexpr std::string_view name = "wait";
  constexpr void description() {}
};

class WaitImpl : public ezs::runtime::PrimitiveOf<Wait> {
 public:
  ezs::runtime::Status on_start(ezs::runtime::PrimitiveContext&) override {
    calls.push_back("on_start");
    return ezs::runtime::Status::running;
  }
  ezs::runtime::Status execute(ezs::runtime::PrimitiveContext&) override {
    calls.push_back("execute");
    return ezs::runtime::Status::running;  // forever, until preempted
  }
  void on_preempt(ezs::runtime::PrimitiveContext&) override { calls.push_back("on_preempt"); }
  void on_end(ezs::runtime::PrimitiveContext&) override { calls.push_back("on_end"); }
};

// Its tree depends on configuration; the value it says is built from a configured one (a temporary string).
struct Announce : ezs::Skill<Announce> {
  static constexpr std::string_view name = "announce";
  constexpr void description() {}
  ezs::any_tree expand(const ezs::LaunchConfig& c) const {
    if (c.get("mode") == "twice")
      return ezs::sequence_star(ezs::child<Say>(ezs::specify<"Text">(std::string("label: ") + c.get("label"))),
                                ezs::child<Say>(ezs::specify<"Text">(c.get("label"))));
    return ezs::sequence_star(ezs::child<Say>(ezs::specify<"Text">(std::string_view("once"))));
  }
};

// A retry count from configuration: what the compiler cannot see is checked when the tree is built at launch.
constexpr unsigned kRetryLine = __LINE__ + 5;  // the retry_on_fail call
struct Retrying : ezs::Skill<Retrying> {
  static constexpr std::string_view name = "retrying";
  constexpr void description() {}
  ezs::any_tree expand(const ezs::LaunchConfig& c) const {
    return ezs::retry_on_fail(std::stoi(c.get("retries", "1")),
                              ezs::child<Say>(ezs::specify<"Text">(std::string_view("again"))));
  }
};

struct Loop : ezs::Skill<Loop> {
  static constexpr std::string_view name = "loop";
  constexpr void description() {}
  ezs::any_tree expand(const ezs::LaunchConfig&) const { return ezs::sequence(ezs::child<Loop>()); }
};

// What the sibling rule lets through runs as the rule says (docs/troubleshooting.md#sibling-contradiction): the
// second take fails as it first starts, since the first one holds the object; the release beside it, in the
// parallel, empties the gripper before the retry starts it again.
// (Take: take_skill.hpp.)
struct Release : ezs::Skill<Release> {
  static constexpr std::string_view name = "release";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {
    pre += Gripper.contain(Object);
    post += ~Gripper.contain(Object);
  }
};
struct TakeAgainBesideRelease : ezs::Skill<TakeAgainBesideRelease> {
  static constexpr std::string_view name = "take_again_beside_release";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() { post += Gripper.contain(Object); }
  constexpr auto expand() const {
    return ezs::sequence_star(ezs::child<Take>(),
                              ezs::parallel_ff(ezs::retry_on_fail(3, ezs::child<Take>()), ezs::child<Release>()));
  }
};
EZS_SKILL_CHECK(TakeAgainBesideRelease);
// What the sequence-restart warning says (docs/troubleshooting.md#sequence-restart): the reactive sequence starts
// the take again on the tick after it succeeded, while wait still runs; the gripper holds the object by then.
constexpr unsigned kRegraspTakeLine = __LINE__ + 6;
struct Regrasp : ezs::Skill<Regrasp> {
  static constexpr std::string_view name = "regrasp";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {}
  constexpr auto expand() const { return ezs::sequence(ezs::child<Take>(), ezs::child<Wait>()); }
};
EZS_SKILL_CHECK(Regrasp);
// What the sequence-rerun warning says (docs/troubleshooting.md#sequence-rerun): started again, the take finds the
// gripper empty, since the release after it emptied it, and takes the object again; on every tick the wait runs.
constexpr unsigned kReworkTakeLine = __LINE__ + 7;
struct Rework : ezs::Skill<Rework> {
  static constexpr std::string_view name = "rework";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {}
  constexpr auto expand() const {
    return ezs::sequence(ezs::sequence_star(ezs::child<Take>(), ezs::child<Release>()), ezs::child<Wait>());
  }
};
EZS_SKILL_CHECK(Rework);

const std::string kContain(ezs::iri_v<skiros::contain>);
class TakeImpl : public ezs::runtime::PrimitiveOf<Take> {
 public:
  ezs::runtime::Status execute(ezs::runtime::PrimitiveContext& c) override {
    c.relate(c[skill.Gripper], kContain, c[skill.Object]);
    return ezs::runtime::Status::success;
  }
};
class ReleaseImpl : public ezs::runtime::PrimitiveOf<Release> {
 public:
  ezs::runtime::Status execute(ezs::runtime::PrimitiveContext& c) override {
    c.unrelate(c[skill.Gripper], kContain, c[skill.Object]);
    return ezs::runtime::Status::success;
  }
};

struct Tree : ezs::runtime::ExecutionObserver {
  std::vector<ezs::runtime::TreeEntry> nodes;
  std::vector<std::string> states;
  std::vector<std::string> failures;  // path: why
  void on_tree(const std::vector<ezs::runtime::TreeEntry>& n) override { nodes = n; }
  void on_state(double, const std::string& path, ezs::runtime::Status s, const std::string& why) override {
    states.push_back(path + ":" + ezs::runtime::to_string(s));
    if (s == ezs::runtime::Status::failure) failures.push_back(path + ": " + why);
  }
};

ezs::runtime::LoadedLaunch demo_world() {
  ezs::runtime::LaunchOptions o;
  o.scene = std::string(EZS_DEMO_DIR) + "/workcell.turtle";
  return ezs::runtime::load_launch(o, EZS_PROJECT_ONTOLOGY);
}

ezs::runtime::SkillRegistry skills() {
  ezs::runtime::SkillRegistry r;
  r.add<Say>();
  r.add<Announce>();
  return r;
}

std::map<std::string, ezs::runtime::PrimitiveFactory> implementations() {
  return {{"say", [] { return std::make_unique<SayImpl>(); }}};
}

/// A task of one skill of type `type`, given the demo workcell's gripper and one of its objects.
ezs::runtime::Task gripper_task(const std::string& type) {
  return ezs::runtime::read_task_text("<task name=\"t\">\n<skill type=\"" + type +
                                          "\" Gripper=\"rparts:GripperEffector-5\" Object=\"skiros:Product-9\"/>\n"
                                          "</task>\n",
                                      "t.xml");
}

/// The launch trees of `task`, which the reactive-sequence warnings (check_sequence_restarts) find one thing in: a
/// warning of code `code` at line `line`.
ezs::runtime::LaunchTrees warned_once(const ezs::runtime::SkillRegistry& registry, const ezs::runtime::Task& task,
                                      const std::string& code, unsigned line) {
  ezs::runtime::Report report;
  auto trees = ezs::runtime::build_launch_trees(&task, registry, {}, report);
  REQUIRE(report.problems.empty());
  ezs::runtime::check_sequence_restarts(registry, trees, report);
  REQUIRE(report.problems.size() == 1);
  CHECK(report.problems[0].code == code);
  CHECK(report.problems[0].line == static_cast<int>(line));
  return trees;
}

/// The gripper skills' primitives: take, release, and a wait that runs until preempted.
std::map<std::string, ezs::runtime::PrimitiveFactory> gripper_primitives() {
  return {{"take", [] { return std::make_unique<TakeImpl>(); }},
          {"release", [] { return std::make_unique<ReleaseImpl>(); }},
          {"wait", [] { return std::make_unique<WaitImpl>(); }}};
}

const ezs::runtime::Task announce_task = ezs::runtime::read_task_text(
    "<task name=\"t\">\n<sequence_star>\n<skill type=\"announce\"/>\n</sequence_star>\n</task>\n", "t.xml");

}  // namespace

TEST_CASE("a configured tree is checked and executed identically: the same nodes, the same bindings") {
  auto world = demo_world();
  const auto registry = skills();
  const ezs::LaunchConfig config{{"mode", "twice"}, {"label", "hi"}};
  ezs::runtime::Report report;
  const ezs::runtime::LaunchTrees trees = ezs::runtime::build_launch_trees(&announce_task, registry, config, report);
  CHECK(report.problems.empty());
  const ezs::any_tree& checked = *trees.tree_of(&ezs::skill_info_v<Announce>);
  CHECK(ezs::check_tree(ezs::skill_info_v<Announce>, checked.view()).empty());
  REQUIRE(checked.nodes.size() == 3);
  REQUIRE(checked.bindings.size() == 2);

  ezs_test::FakeEnvironment env;
  Tree observer;
  said.clear();
  ezs::runtime::Executor executor(implementations(), *world.scene, env, observer);
  const auto result = executor.run(trees);
  CHECK(result.status == ezs::runtime::Status::success);
  // The nodes that ran are the checked records, and each said what its checked binding specifies.
  std::vector<std::string> paths;
  for (const auto& n : observer.nodes) paths.push_back(n.path);
  CHECK(paths == std::vector<std::string>{"t/sequence_star@2", "t/sequence_star@2/announce@3",
                                          "t/sequence_star@2/announce@3/sequence_star#0",
                                          "t/sequence_star@2/announce@3/sequence_star#0/say#1",
                                          "t/sequence_star@2/announce@3/sequence_star#0/say#2"});
  CHECK(said == std::vector<std::string>{std::string(checked.bindings[0].value.text),
                                         std::string(checked.bindings[1].value.text)});
  CHECK(said == std::vector<std::string>{"label: hi", "hi"});
}

TEST_CASE("values from the configuration are owned by the tree: it runs after the configuration is gone") {
  auto world = demo_world();
  const auto registry = skills();
  ezs::runtime::Report report;
  ezs::runtime::LaunchTrees trees;
  {
    ezs::LaunchConfig config;
    config.set("mode", "twice");
    config.set("label", std::string(40, 'x'));  // longer than any small-string buffer: on the heap
    trees = ezs::runtime::build_launch_trees(&announce_task, registry, config, report);
  }
  ezs_test::FakeEnvironment env;
  Tree observer;
  said.clear();
  ezs::runtime::Executor executor(implementations(), *world.scene, env, observer);
  CHECK(executor.run(trees).status == ezs::runtime::Status::success);
  CHECK(said == std::vector<std::string>{"label: " + std::string(40, 'x'), std::string(40, 'x')});
}

TEST_CASE("a primitive without an implementation fails the run before the first tick") {
  auto world = demo_world();
  const auto registry = skills();
  ezs::runtime::Report report;
  const auto trees = ezs::runtime::build_launch_trees(&announce_task, registry, {}, report);
  ezs_test::FakeEnvironment env;
  Tree observer;
  ezs::runtime::Executor executor({}, *world.scene, env, observer);
  const auto result = executor.run(trees);
  CHECK(result.status == ezs::runtime::Status::failure);
  CHECK(result.failure == "t/sequence_star@2/announce@3/sequence_star#0/say#1: no implementation of primitive 'say'");
  CHECK(observer.states.empty());
  CHECK(env.t == 0);
}

TEST_CASE("missing-primitive: a primitive the task reaches through a compound, without an implementation") {
  auto world = demo_world();
  const auto registry = skills();  // Say is registered as a description only
  ezs::runtime::LaunchInputs in;
  in.skills = &registry;
  in.task = &announce_task;
  in.scene = world.scene.get();
  in.loaded = world.ontology.get();
  const auto checked = ezs::runtime::check_launch_trees(in);
  std::vector<std::string> found;
  for (const auto& p : checked.report.problems)
    if (p.code == "missing-primitive") found.push_back(p.message);
  CHECK(found == std::vector<std::string>{"compound skill 'announce' has the child 'say', a primitive skill this "
                                          "program has no implementation of: it would fail when it starts"});
  ezs::runtime::SkillRegistry implemented;
  implemented.add<Say>(/*implemented=*/true);
  implemented.add<Announce>();
  in.skills = &implemented;
  for (const auto& p : ezs::runtime::check_launch_trees(in).report.problems) CHECK(p.code != "missing-primitive");
}

TEST_CASE("two skills with one name in a registry are an error, never a replacement") {
  ezs::runtime::SkillRegistry r;
  r.add<Say>();
  CHECK_THROWS_WITH_AS(r.add<Say>(), "two skills are named 'say' [docs/troubleshooting.md#duplicate-skill]",
                       std::invalid_argument);
}

TEST_CASE("a primitive its parent stops ticking gets on_preempt, then on_end, the node fails as preempted") {
  auto world = demo_world();
  ezs::runtime::SkillRegistry registry;
  registry.add_implementation<WaitImpl>();
  registry.add<Say>(true);
  const auto task = ezs::runtime::read_task_text(
      "<task name=\"t\">\n<parallel_fs>\n<skill type=\"wait\"/>\n<sequence_star>\n<skill type=\"say\" Text=\"a\"/>\n"
      "<skill type=\"say\" Text=\"b\"/>\n</sequence_star>\n</parallel_fs>\n</task>\n",
      "t.xml");
  ezs::runtime::Report report;
  const auto trees = ezs::runtime::build_launch_trees(&task, registry, {}, report);
  ezs_test::FakeEnvironment env;
  Tree observer;
  calls.clear();
  said.clear();
  auto impl = implementations();
  impl.merge(registry.implementations());
  ezs::runtime::Executor executor(std::move(impl), *world.scene, env, observer);
  const auto result = executor.run(trees);
  CHECK(result.status == ezs::runtime::Status::success);  // the sequence finished first
  CHECK(said == std::vector<std::string>{"a", "b"});
  CHECK(calls == std::vector<std::string>{"on_start", "execute", "on_preempt", "on_end"});
  CHECK(observer.states ==
        std::vector<std::string>{
            "t/parallel_fs@2:running", "t/parallel_fs@2/wait@3:running", "t/parallel_fs@2/sequence_star@4:running",
            "t/parallel_fs@2/sequence_star@4/say@5:running", "t/parallel_fs@2/sequence_star@4/say@5:success",
            "t/parallel_fs@2/sequence_star@4/say@6:running", "t/parallel_fs@2/sequence_star@4/say@6:success",
            "t/parallel_fs@2/sequence_star@4:success", "t/parallel_fs@2/wait@3:failure", "t/parallel_fs@2:success"});
}

TEST_CASE("retry-count: a configured retry count out of range is a launch error naming the line") {
  ezs::runtime::SkillRegistry registry;
  registry.add<Say>(true);
  registry.add<Retrying>();
  ezs::runtime::Report report;
  const auto trees = ezs::runtime::build_launch_trees(nullptr, registry, {{"retries", "-1"}}, report);
  REQUIRE(report.problems.size() == 1);
  CHECK(report.problems[0].code == "retry-count");
  CHECK(report.problems[0].line == static_cast<int>(kRetryLine));
  CHECK(report.problems[0].message == "compound skill 'retrying': retry_on_fail(-1, ...) needs 0..1000 retries");
  CHECK_FALSE(trees.runnable);
  ezs::runtime::Report fine;
  CHECK(ezs::runtime::build_launch_trees(nullptr, registry, {{"retries", "1000"}}, fine).runnable);
  CHECK(fine.problems.empty());
}

TEST_CASE("a compound skill that contains itself is reported at launch and does not run") {
  ezs::runtime::SkillRegistry registry;
  registry.add<Loop>();
  ezs::runtime::Report report;
  const auto trees = ezs::runtime::build_launch_trees(nullptr, registry, {}, report);
  REQUIRE(report.problems.size() == 1);
  CHECK(report.problems[0].code == "compound-cycle");
  CHECK(report.problems[0].message ==
        "compound skill 'loop' has 'loop' as a descendant of itself ('loop' -> 'loop'): its tree would never end");
  CHECK_FALSE(trees.runnable);
}

TEST_CASE("a retry beside a parallel sibling, which the sibling rule lets through, succeeds when run") {
  auto world = demo_world();
  ezs::runtime::SkillRegistry registry;
  registry.add<Take>(true);
  registry.add<Release>(true);
  registry.add<TakeAgainBesideRelease>();
  const ezs::runtime::Task task = gripper_task("take_again_beside_release");
  ezs::runtime::Report report;
  const auto trees = ezs::runtime::build_launch_trees(&task, registry, {}, report);
  CHECK(report.problems.empty());
  REQUIRE(trees.runnable);
  const auto primitives = gripper_primitives();
  ezs_test::FakeEnvironment env;
  Tree observer;
  ezs::runtime::Executor executor(primitives, *world.scene, env, observer);
  CHECK(executor.run(trees).status == ezs::runtime::Status::success);
  // The retried take fails as it first starts, the release succeeds in the same tick, the retry then takes again.
  const std::string root = "t/take_again_beside_release@2";
  const std::string parallel = root + "/sequence_star#0/parallel_ff#2";
  const std::string retried = parallel + "/retry_on_fail#3/take#4";
  CHECK(observer.states ==
        std::vector<std::string>{root + ":running", root + "/sequence_star#0:running",
                                 root + "/sequence_star#0/take#1:running", root + "/sequence_star#0/take#1:success",
                                 parallel + ":running", parallel + "/retry_on_fail#3:running", retried + ":running",
                                 retried + ":failure", parallel + "/release#5:running", parallel + "/release#5:success",
                                 retried + ":running", retried + ":success", parallel + "/retry_on_fail#3:success",
                                 parallel + ":success", root + "/sequence_star#0:success", root + ":success"});
  CHECK(world.scene->holds(world.scene->expand("rparts:GripperEffector-5"), kContain,
                           world.scene->expand("skiros:Product-9")));
}

TEST_CASE("sequence-restart: a take in a reactive sequence is started again while the next child runs, and fails") {
  auto world = demo_world();
  ezs::runtime::SkillRegistry registry;
  registry.add<Take>(true);
  registry.add<Wait>(true);
  registry.add<Regrasp>();
  const ezs::runtime::Task task = gripper_task("regrasp");
  const auto trees = warned_once(registry, task, "sequence-restart", kRegraspTakeLine);
  const auto primitives = gripper_primitives();
  calls.clear();
  ezs_test::FakeEnvironment env;
  Tree observer;
  ezs::runtime::Executor executor(primitives, *world.scene, env, observer);
  CHECK(executor.run(trees).status == ezs::runtime::Status::failure);
  // Tick 1: the take succeeds, the wait starts. Tick 2: the sequence starts the take again, which cannot.
  const std::string seq = "t/regrasp@2/sequence#0";
  CHECK(observer.states == std::vector<std::string>{"t/regrasp@2:running", seq + ":running", seq + "/take#1:running",
                                                    seq + "/take#1:success", seq + "/wait#2:running",
                                                    seq + "/take#1:running", seq + "/take#1:failure",
                                                    seq + "/wait#2:failure", seq + ":failure", "t/regrasp@2:failure"});
  CHECK(observer.failures.front() == seq +
                                         "/take#1: cannot start: pre-condition ~Gripper.skiros:contain(Object) (line " +
                                         std::to_string(kTakePreLine) + ") does not hold");
  CHECK(calls == std::vector<std::string>{"on_start", "execute", "on_preempt", "on_end"});  // wait: one tick
}

TEST_CASE("sequence-rerun: a take and release in a reactive sequence are done again on every tick the wait runs") {
  auto world = demo_world();
  ezs::runtime::SkillRegistry registry;
  registry.add<Take>(true);
  registry.add<Release>(true);
  registry.add<Wait>(true);
  registry.add<Rework>();
  const ezs::runtime::Task task = gripper_task("rework");
  const auto trees = warned_once(registry, task, "sequence-rerun", kReworkTakeLine);
  const auto primitives = gripper_primitives();
  calls.clear();
  ezs_test::FakeEnvironment env;
  Tree observer;
  ezs::runtime::Executor executor(primitives, *world.scene, env, observer);
  CHECK(executor.run(trees, 2).status == ezs::runtime::Status::failure);  // out of time: the wait never ends
  const std::string seq = "t/rework@2/sequence#0";
  const std::string star = seq + "/sequence_star#1";
  const std::vector<std::string> take_and_release = {star + ":running",           star + "/take#2:running",
                                                     star + "/take#2:success",    star + "/release#3:running",
                                                     star + "/release#3:success", star + ":success"};
  std::vector<std::string> expected = {"t/rework@2:running", seq + ":running"};
  for (int tick = 0; tick < 3; ++tick) {  // the wait starts on the first
    expected.insert(expected.end(), take_and_release.begin(), take_and_release.end());
    if (tick == 0) expected.push_back(seq + "/wait#4:running");
  }
  expected.insert(expected.end(), {seq + "/wait#4:failure", seq + ":failure", "t/rework@2:failure"});
  CHECK(observer.states == expected);  // three ticks: the take and the release in each, the wait preempted at last
}
