// End to end: the demo in the simulated workcell, a task refused at launch, the demo in a reactive sequence (a
// warning at launch, and the failure it names when run), a disturbance that preempts place.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "ezskiros/library/run_session.hpp"
#include "sessions.hpp"

using namespace ezs;

namespace {
const std::string S = "http://rvmi.aau.dk/ontologies/skiros.owl#";
const std::string R = "http://www.inf.ufrgs.br/phi-group/ontologies/RParts.owl#";
const std::string kScene = std::string(EZS_DEMO_DIR) + "/workcell.turtle";
const std::string kTask = std::string(EZS_DEMO_DIR) + "/pick_and_place.xml";

library::RunOptions demo(std::uint64_t seed) {
  return ezs_e2e::task(kScene, kTask, seed);
}
// The demo task with its Object renamed to one the scene lacks, written to dir/task.xml.
// The demo task with its first `count` occurrences of `from` replaced by `to`, written to dir/task.xml.
std::string demo_task_with(const std::string& dir, const std::string& from, const std::string& to, std::size_t count) {
  std::filesystem::create_directories(dir);
  std::ifstream in(kTask);
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  for (std::size_t at = text.find(from); at != std::string::npos && count-- > 0; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  std::ofstream(dir + "/task.xml") << text;
  return dir + "/task.xml";
}
// The demo task with pick's Object renamed to one the scene lacks.
std::string task_with_missing_object(const std::string& dir) {
  return demo_task_with(dir, "Object=\"skiros:Product-9\"", "Object=\"skiros:Product-99\"", 1);
}
}  // namespace

TEST_CASE("the demo succeeds for 10 seeds: the cup ends on spot_b, upright, and the world model says so") {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    CAPTURE(seed);
    std::ostringstream out, err;
    const auto r = library::run_session(demo(seed), out, err);
    const std::string log = out.str() + err.str();
    REQUIRE_MESSAGE(r.exit_code == 0, log);
    const Eigen::Isometry3d cup = r.environment->sim().object_pose(S + "Product-9");
    CHECK((cup.translation() - Eigen::Vector3d(0.45, -0.3, 0.05)).norm() < 0.02);
    CHECK((cup.linear() * Eigen::Vector3d::UnitZ()).z() > std::cos(10.0 * M_PI / 180.0));  // upright
    CHECK_FALSE(r.environment->sim().held().has_value());
    const auto& world = *r.loaded->scene;
    CHECK(world.holds(S + "TableSpot-7", S + "contain", S + "Product-9"));
    CHECK_FALSE(world.holds(S + "TableSpot-6", S + "contain", S + "Product-9"));
    CHECK_FALSE(world.holds(R + "GripperEffector-5", S + "contain", S + "Product-9"));
    CHECK(world.holds(R + "ArmDevice-3", S + "at", S + "ApproachPose-11"));
  }
}

TEST_CASE("a task whose Object does not exist is refused at launch: exit 1, nothing simulated") {
  const std::string dir = std::filesystem::temp_directory_path() / "ezs_e2e_refused";
  auto o = demo(1);
  o.launch.task = task_with_missing_object(dir);
  std::ostringstream out, err;
  const auto r = library::run_session(o, out, err);
  CHECK(r.exit_code == 1);
  CHECK_FALSE(r.simulated);
  CHECK(r.environment == nullptr);
  CHECK(out.str().find(
            "skill 'pick' parameter 'Object' is skiros:Product-99, which is not in the scene [missing-element]") !=
        std::string::npos);
  CHECK(out.str().find("ezskiros run: refused: problems found at launch; nothing moved") != std::string::npos);
}

TEST_CASE(
    "the demo in a reactive sequence: the launch warns that pick fails when started again, and the run shows it") {
  const std::string dir = std::filesystem::temp_directory_path() / "ezs_e2e_reactive";
  auto o = demo(1);
  o.launch.task = demo_task_with(dir, "sequence_star", "sequence", std::string::npos);
  std::ostringstream out, err;
  const auto r = library::run_session(o, out, err);
  REQUIRE(r.report.problems.size() == 1);
  CHECK(r.report.problems[0].code == "sequence-restart");
  CHECK(r.report.problems[0].line == 4);  // the pick
  CHECK(r.report.problems[0].message.rfind("task 'demo': 'pick' is started again on every tick", 0) == 0);
  // A warning: the run goes ahead. Place starts its motion; on the next tick the sequence starts pick again,
  // with the cup in the gripper, and the task fails there.
  CHECK(r.simulated);
  CHECK(r.exit_code == 1);
  CHECK(r.result.status == runtime::Status::failure);
  CHECK(r.result.failure.rfind("demo/sequence@3/pick@4: cannot start: pre-condition", 0) == 0);
}

TEST_CASE("a refused run still writes its record: the launch report, no scene, no samples") {
  const std::string dir = std::filesystem::temp_directory_path() / "ezs_e2e_refused_record";
  auto o = demo(1);
  o.launch.task = task_with_missing_object(dir);
  o.record = dir + "/refused.json";
  std::ostringstream out, err;
  CHECK(library::run_session(o, out, err).exit_code == 1);
  const auto j = nlohmann::json::parse(std::ifstream(o.record));
  CHECK(j["outcome"] == "refused at launch");
  CHECK(j["scene"].is_null());
  CHECK(j["samples"].empty());
  CHECK(j["report"]["errors"] == 1);
  CHECK(j["report"]["problems"][0]["code"] == "missing-element");
  CHECK(j["report"]["problems"][0]["file"] == o.launch.task);
}

TEST_CASE("the record describes the scene as simulated and the run: link poses per sample, tcp paths per plan") {
  const std::string path = (std::filesystem::temp_directory_path() / "ezs_e2e_record.json").string();
  auto o = demo(1);
  o.record = path;
  std::ostringstream out, err;
  const auto r = library::run_session(o, out, err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(std::ifstream(path));
  CHECK(j["format"] == "ezskiros-record/2");
  CHECK(j["report"].is_null());  // a clean launch
  // The whole tree, before it ran: the task's root, pick and place, their trees (a sequence_star of 6 and 5).
  std::set<std::string> tree;
  for (const auto& n : j["tree"]) tree.insert(n["node"].get<std::string>());
  CHECK(tree.size() == 1 + (2 + 6) + (2 + 5));
  CHECK(j["tree"][0]["node"] == "demo/sequence_star@3");
  CHECK(j["tree"][0]["parent"] == "demo");
  CHECK(tree.count("demo/sequence_star@3/place@5/sequence_star#0/wm_move_object#5") == 1);
  for (const auto& e : j["events"]) CHECK(tree.count(e["node"].get<std::string>()) == 1);
  const auto& links = j["scene"]["links"];
  REQUIRE(links.size() == 10);  // the URDF's links with shapes: base to wrist_3, tool0, two fingers
  CHECK(links[0]["name"] == "base_link");
  CHECK(links[8]["finger"] == true);
  CHECK(j["scene"]["joints"].size() == 6);
  CHECK(j["scene"]["objects"].size() == 3);
  for (const auto& s : j["samples"]) CHECK(s["links"].size() == links.size());
  // The last sample's tool0 pose is the simulated flange's.
  const auto& env = *r.environment;
  const auto& last = j["samples"].back();
  std::size_t tool0 = 0;
  while (links[tool0]["name"] != "tool0") ++tool0;
  const auto& p = last["links"][tool0];
  std::size_t tool0_link = 0;
  while (env.arm().links()[tool0_link].name != "tool0") ++tool0_link;
  const Eigen::Isometry3d flange = r.environment->sim().link_pose(tool0_link).value();
  CHECK(std::abs(p[0].get<double>() - flange.translation().x()) < 1e-3);
  CHECK(std::abs(p[2].get<double>() - flange.translation().z()) < 1e-3);
  // Each plan's drawn tcp path starts where the tcp was and ends at the planned goal's tcp.
  REQUIRE(j["trajectories"].size() == 6);
  for (const auto& t : j["trajectories"]) {
    CHECK(t["node"].get<std::string>().find("/move_arm#") != std::string::npos);
    const auto& last_q = t["waypoints"].back();
    planner::Joints goal(env.arm().dof());
    for (int k = 0; k < env.arm().dof(); ++k) goal[k] = last_q[static_cast<std::size_t>(k)].get<double>();
    const Eigen::Vector3d end = env.arm().fk(goal).translation();
    const auto& drawn = t["tcp_path"].back();
    CHECK((Eigen::Vector3d(drawn[0], drawn[1], drawn[2]) - end).norm() < 1e-3);
    CHECK(t["tcp_path"].size() >= t["waypoints"].size());
  }
}

TEST_CASE(
    "the cup knocked out of the gripper mid-motion preempts place and leaves the world model matching the simulation") {
  auto o = demo(1);
  o.disturbance = library::Disturbance{5.0, Eigen::Vector3d(0, 0.04, 0)};  // during place's first move
  std::ostringstream out, err;
  const auto r = library::run_session(o, out, err);
  CHECK(r.exit_code == 1);
  CHECK(r.result.status == runtime::Status::failure);
  CHECK(r.result.failure.find("/place@5") != std::string::npos);
  CHECK(r.result.failure.find("preempted: hold-condition Gripper.skiros:contain(Object) violated") !=
        std::string::npos);
  const auto& world = *r.loaded->scene;
  auto& sim = r.environment->sim();
  CHECK_FALSE(sim.held().has_value());
  CHECK_FALSE(world.holds(R + "GripperEffector-5", S + "contain", S + "Product-9"));
  // The cup came to rest on the table, and the world model has it there, in one place.
  CHECK(sim.object_pose(S + "Product-9").translation().z() < 0.1);
  const auto containers = world.subjects(S + "contain", S + "Product-9");
  REQUIRE(containers.size() == 1);
  const std::string at = world.curie(containers.front());
  CAPTURE(at);
  CAPTURE(sim.object_pose(S + "Product-9").translation().transpose());
  CHECK((at == "skiros:Workstation-1" || at == "skiros:TableSpot-6" || at == "skiros:TableSpot-7"));
  // And the arm stopped: no trajectory is running any more.
  r.environment->sim().run_for(1.0);
  const auto q1 = sim.joints();
  sim.run_for(0.5);
  CHECK((sim.joints() - q1).cwiseAbs().maxCoeff() < 1e-3);
}

TEST_CASE("stow takes its place from the configuration file and runs: the cup ends on spot_b, and hold keeps it") {
  library::RunOptions o = demo(1);
  o.launch.task = std::string(EZS_DEMO_DIR) + "/stow.xml";
  o.launch.config_file = std::string(EZS_DEMO_DIR) + "/stow.yaml";
  {
    std::ostringstream out, err;
    const auto r = library::run_session(o, out, err);
    const std::string log = out.str() + err.str();
    REQUIRE_MESSAGE(r.exit_code == 0, log);
    const Eigen::Isometry3d cup = r.environment->sim().object_pose(S + "Product-9");
    CHECK((cup.translation() - Eigen::Vector3d(0.45, -0.3, 0.05)).norm() < 0.02);
    CHECK(r.loaded->scene->holds(S + "TableSpot-7", S + "contain", S + "Product-9"));
    CHECK_FALSE(r.environment->sim().held().has_value());
  }
  // --config overrides the file: the other alternative, which needs no place.
  o.launch.config.set("stow.release", "hold");
  std::ostringstream out, err;
  const auto r = library::run_session(o, out, err);
  const std::string log = out.str() + err.str();
  REQUIRE_MESSAGE(r.exit_code == 0, log);
  CHECK(r.loaded->scene->holds(R + "GripperEffector-5", S + "contain", S + "Product-9"));
  CHECK(r.environment->sim().held().has_value());
}
