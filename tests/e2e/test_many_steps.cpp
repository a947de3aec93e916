// Tasks of many steps in the simulated workcell, and the frame tree they rely on: poses are given in the frame
// their skiros:BaseFrameId names, an object that comes to rest somewhere new is written back into the world
// model, so what is attached to it (its grasp and approach poses) moves with it.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>
#include "../test_support.hpp"

#include "ezskiros/library/run_session.hpp"
#include "ezskiros/runtime/check_command.hpp"
#include "sessions.hpp"

using namespace ezs;

namespace {
using ezs_e2e::miss;
using ezs_e2e::S;
using ezs_e2e::task;
const std::string kData = EZS_TEST_DATA;

/// The world model agrees with the simulation about where `object` is, to 5 mm.
void world_model_agrees(const library::RunOutcome& r, const std::string& object) {
  const runtime::WorldModel& world = *r.loaded->scene;
  const Eigen::Vector3d known = library::element_frame(world, runtime::FrameIndex(world), S + object).translation();
  CHECK((known - r.environment->sim().object_pose(S + object).translation()).norm() < 0.005);
}
}  // namespace

TEST_CASE("there and back again: the cup to spot_b, then onto spot_a, which the first pick emptied") {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    CAPTURE(seed);
    std::ostringstream out, err;
    const auto r = library::run_session(task(kData + "/relay.turtle", kData + "/there_and_back.xml", seed), out, err);
    REQUIRE_MESSAGE(r.exit_code == 0, (out.str() + err.str()));
    CHECK(miss(r, "Product-9", "TableSpot-6") < 0.02);
    CHECK(r.loaded->scene->holds(S + "TableSpot-6", S + "contain", S + "Product-9"));
    CHECK_FALSE(r.loaded->scene->holds(S + "TableSpot-7", S + "contain", S + "Product-9"));
    world_model_agrees(r, "Product-9");
  }
}

TEST_CASE("two objects one after the other: the cup to spot_b, then the mug onto spot_a, emptied by the first") {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    CAPTURE(seed);
    std::ostringstream out, err;
    const auto r = library::run_session(task(kData + "/relay.turtle", kData + "/two_cups.xml", seed), out, err);
    REQUIRE_MESSAGE(r.exit_code == 0, (out.str() + err.str()));
    CHECK(miss(r, "Product-9", "TableSpot-7") < 0.02);
    CHECK(miss(r, "Product-16", "TableSpot-6") < 0.02);
    CHECK(r.loaded->scene->holds(S + "TableSpot-6", S + "contain", S + "Product-16"));
    CHECK(r.loaded->scene->holds(S + "TableSpot-7", S + "contain", S + "Product-9"));
    world_model_agrees(r, "Product-9");
    world_model_agrees(r, "Product-16");
  }
}

TEST_CASE("one skill whose tree is built at start: a pick_and_place per object, the same as two_cups") {
  ezs_test::TempDir dir("each_cup");
  library::RunOptions o = task(kData + "/relay.turtle", kData + "/each_cup.xml", 1);
  o.record = dir.file("record.json");
  std::ostringstream out, err;
  const auto r = library::run_session(o, out, err);
  REQUIRE_MESSAGE(r.exit_code == 0, (out.str() + err.str()));
  CHECK(miss(r, "Product-9", "TableSpot-7") < 0.02);
  CHECK(miss(r, "Product-16", "TableSpot-6") < 0.02);
  CHECK(r.loaded->scene->holds(S + "TableSpot-6", S + "contain", S + "Product-16"));
  CHECK(r.loaded->scene->holds(S + "TableSpot-7", S + "contain", S + "Product-9"));
  // The tree was built when the skill started, from its values: one child per object, in order, both in the
  // record's tree and run to success.
  std::ifstream in(o.record);
  const nlohmann::json record = nlohmann::json::parse(in);
  const std::string each = "each_cup/pick_and_place_each@3/sequence_star#0/";
  std::vector<std::string> children, succeeded;
  for (const auto& n : record.at("tree"))
    if (n.at("parent") == each.substr(0, each.size() - 1)) children.push_back(n.at("node"));
  for (const auto& e : record.at("events"))
    if (e.at("state") == "success" && e.at("node").get<std::string>().rfind(each, 0) == 0 &&
        e.at("node").get<std::string>().find('/', each.size()) == std::string::npos)
      succeeded.push_back(e.at("node"));
  const std::vector<std::string> expected = {each + "pick_and_place#1", each + "pick_and_place#2"};
  CHECK(children == expected);
  CHECK(succeeded == expected);
}

TEST_CASE("pick_and_place_each: the launch check holds the task's objects and targets against the scene") {
  ezs_test::TempDir dir("each_wrong");
  const std::string file = dir.file("each.xml");
  std::ofstream(file) << "<task name=\"each\">\n<skill type=\"pick_and_place_each\" Objects=\"skiros:Product-9 "
                         "skiros:TableSpot-7\" Targets=\"skiros:TableSpot-7 skiros:Product-16\" "
                         "Gripper=\"rparts:GripperEffector-5\"/>\n</task>\n";
  std::ostringstream out, err;
  const auto r = library::run_session(task(kData + "/relay.turtle", file, 1), out, err);
  CHECK(r.exit_code == 1);
  const std::string report = out.str() + err.str();
  CHECK(report.find("each.xml:2: error: skill 'pick_and_place_each' parameter 'Objects' names skiros:TableSpot-7, a "
                    "skiros:TableSpot; its tree, built at start, needs a skiros:Product [element-class]") !=
        std::string::npos);
  CHECK(report.find("each.xml:2: error: skill 'pick_and_place_each' parameter 'Targets' names skiros:Product-16, a "
                    "skiros:Product; its tree, built at start, needs a skiros:Location [element-class]") !=
        std::string::npos);
}

TEST_CASE("the demo workcell: pick, place, pick, place (the grasp poses follow the cup)") {
  ezs_test::TempDir dir("pick_place_twice");
  const std::string file = dir.file("twice.xml");
  const std::string pp =
      "<skill type=\"pick_and_place\" Object=\"skiros:Product-9\" "
      "Gripper=\"rparts:GripperEffector-5\" Target=\"skiros:TableSpot-7\"/>\n";
  std::ofstream(file) << "<task name=\"twice\">\n<sequence_star>\n" << pp << pp << "</sequence_star>\n</task>\n";
  std::ostringstream out, err;
  const auto r = library::run_session(task(std::string(EZS_DEMO_DIR) + "/workcell.turtle", file, 1), out, err);
  REQUIRE_MESSAGE(r.exit_code == 0, (out.str() + err.str()));
  CHECK(miss(r, "Product-9", "TableSpot-7") < 0.02);
  // The grasp pose, given in the cup's frame, is where the cup now is: 2 cm above its centre on spot_b.
  const runtime::WorldModel& world = *r.loaded->scene;
  const Eigen::Vector3d grasp =
      library::element_frame(world, runtime::FrameIndex(world), S + "GraspingPose-12").translation();
  CHECK((grasp - r.environment->sim().object_pose(S + "Product-9").translation() - Eigen::Vector3d(0, 0, 0.02)).norm() <
        0.005);
  world_model_agrees(r, "Product-9");
}

TEST_CASE("the real SkiROS2 scene's nested frames resolve to the poses computed by hand") {
  ezs_test::require_shared();
  runtime::LaunchOptions o;
  o.ontologies = {ezs_test::shared("owl/skiros.owl"), ezs_test::shared("owl/skirosExtra.owl")};
  for (const char* f : {"RParts.owl", "cora.owl", "coraX.owl", "sumo.owl"})
    o.ontologies.push_back(ezs_test::shared(std::string("owl/IEEE-1872-2015/") + f));
  o.scene = ezs_test::shared("scenes/skill_learning_simulation.turtle");
  const auto loaded = runtime::load_launch(o, EZS_PROJECT_ONTOLOGY);
  const runtime::WorldModel& world = *loaded.scene;
  const runtime::FrameIndex frames(world);
  // skiros:Container-4: at (0.5, 0, 0.05) in "world", turned half a turn about y (q = (w, x, y, z) = (~0, 0, -1, ~0)).
  // skiros:ObservationPose-5: (0, 0, -0.4) in skiros:Container-4's frame, so 0.4 m above the container's origin.
  const Eigen::Isometry3d container = library::element_frame(world, frames, S + "Container-4");
  const Eigen::Isometry3d pose = library::element_frame(world, frames, S + "ObservationPose-5");
  CHECK((container.translation() - Eigen::Vector3d(0.5, 0, 0.05)).norm() < 1e-6);
  CHECK((pose.translation() - Eigen::Vector3d(0.5, 0, 0.45)).norm() < 1e-6);
  CHECK((pose.linear() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d(0, 0, -1)).norm() < 1e-6);
  CHECK(frames.base_frame(*world.find(S + "ObservationPose-5")).element == S + "Container-4");
  CHECK(frames.base_frame(*world.find("http://www.inf.ufrgs.br/phi-group/ontologies/RParts.owl#ArmDevice-2")).element ==
        "http://www.inf.ufrgs.br/phi-group/ontologies/cora.owl#Robot-1");
}

TEST_CASE("the demo on the real UR5 (../shared/robots): its collision meshes, the mounted parallel gripper") {
  const std::string robots = std::string(EZS_SHARED_DIR) + "/../robots";
  const std::string urdf = robots + "/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf";
  if (!std::filesystem::exists(urdf)) {
    MESSAGE("../shared/robots is absent: skipped");
    return;
  }
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    CAPTURE(seed);
    library::RunOptions o =
        task(std::string(EZS_DEMO_DIR) + "/workcell.turtle", std::string(EZS_DEMO_DIR) + "/pick_and_place.xml", seed);
    o.robot.urdf = urdf;
    o.robot.package_paths = {robots};
    std::ostringstream out, err;
    const auto r = library::run_session(o, out, err);
    REQUIRE_MESSAGE(r.exit_code == 0, (out.str() + err.str()));
    CHECK(miss(r, "Product-9", "TableSpot-7") < 0.02);
    CHECK(err.str().find("mounted ezskiros's parallel gripper there") != std::string::npos);
    const auto& arm = r.environment->arm();
    CHECK(arm.links()[static_cast<std::size_t>(arm.tip_link())].name == "ezs_tcp");
    int meshes = 0;
    for (const auto& l : arm.links())
      for (const auto& s : l.shapes) meshes += s.kind == planner::Shape::Kind::mesh;
    CHECK(meshes == 7);
  }
  // The same with the meshes as their convex hulls (--convex-hulls).
  library::RunOptions o =
      task(std::string(EZS_DEMO_DIR) + "/workcell.turtle", std::string(EZS_DEMO_DIR) + "/pick_and_place.xml", 1);
  o.robot = {urdf, "", {robots}, true, ""};
  std::ostringstream out, err;
  const auto r = library::run_session(o, out, err);
  REQUIRE_MESSAGE(r.exit_code == 0, (out.str() + err.str()));
  CHECK(miss(r, "Product-9", "TableSpot-7") < 0.02);
  int hulls = 0;
  for (const auto& l : r.environment->arm().links())
    for (const auto& s : l.shapes) hulls += s.kind == planner::Shape::Kind::convex;
  CHECK(hulls == 7);
}

TEST_CASE("the demo on a 7-joint arm: redundant inverse kinematics, seven joints planned and simulated") {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    CAPTURE(seed);
    library::RunOptions o =
        task(std::string(EZS_DEMO_DIR) + "/workcell.turtle", std::string(EZS_DEMO_DIR) + "/pick_and_place.xml", seed);
    o.robot.urdf = EZS_ARM7_URDF;
    std::ostringstream out, err;
    const auto r = library::run_session(o, out, err);
    REQUIRE_MESSAGE(r.exit_code == 0, (out.str() + err.str()));
    CHECK(miss(r, "Product-9", "TableSpot-7") < 0.02);
    CHECK(r.environment->arm().dof() == 7);
    CHECK(r.environment->sim().joints().size() == 7);
  }
}
