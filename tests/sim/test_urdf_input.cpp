// The robot as an input: a URDF's tip, its meshes on the package path, and what it lacks, said with the file and
// the line (the real UR5 of ../shared/robots, example-robot-data; skipped without it).
#include <console_bridge/console.h>
#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "edited_arm.hpp"
#include "ezskiros/planner/arm_model.hpp"
#include "ezskiros/planner/urdf_resources.hpp"
#include "ezskiros/sim/ode_collision_checker.hpp"

using ezs::planner::ArmModel;
using ezs_test::load_error;

namespace {
const std::string kRobots = EZS_ROBOTS_DIR;
const std::string kUr5 = kRobots + "/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf";

bool have_robots() {
  if (std::filesystem::exists(kUr5)) return true;
  MESSAGE("../shared/robots is absent: skipped");
  return false;
}
}  // namespace

TEST_CASE("without --tip, the tip is the end of the longest serial chain: the demo arm's tcp, not a finger") {
  const ArmModel arm = ArmModel::from_urdf(EZS_ARM_URDF);
  CHECK(arm.links()[static_cast<std::size_t>(arm.tip_link())].name == "tcp");
  CHECK(arm.warnings().empty());
  CHECK(arm.finger_limits().size() == 2);
}

TEST_CASE("the real UR5: meshes on the package path become collision geometry, two equally long chains") {
  if (!have_robots()) return;
  const ArmModel arm = ArmModel::from_urdf(kUr5, "", {kRobots});
  CHECK(arm.limits().size() == 6);
  // ee_link and tool0 end equally long chains: tool0, the flange frame a gripper mounts on (z out of the flange).
  CHECK(arm.links()[static_cast<std::size_t>(arm.tip_link())].name == "tool0");
  REQUIRE(arm.warnings().size() == 1);
  CHECK(arm.warnings()[0] == kUr5 +
                                 ": the longest serial chains end at tool0, ee_link; the tip is tool0 (--tip "
                                 "chooses another)");
  // Every link of the chain with a collision mesh has it as a triangle mesh (binary STL, read with Assimp).
  int meshes = 0;
  for (const auto& l : arm.links())
    for (const auto& shape : l.shapes) {
      if (shape.kind != ezs::planner::Shape::Kind::mesh) continue;  // ee_link, off the chain: a 1 cm box
      CAPTURE(l.name);
      CHECK(shape.mesh->triangles.size() % 3 == 0);
      CHECK(shape.mesh->triangles.size() > 3 * 400);
      CHECK((shape.size.array() > 0.02).all());  // the base is 2.4 cm thick
      CHECK((shape.size.array() < 0.6).all());   // the upper arm is 54 cm long
      ++meshes;
    }
  CHECK(meshes == 7);  // base, shoulder, upper arm, forearm, three wrist links
  const ArmModel ee = ArmModel::from_urdf(kUr5, "ee_link", {kRobots});
  CHECK(ee.links()[static_cast<std::size_t>(ee.tip_link())].name == "ee_link");
  CHECK(ee.warnings().empty());
  CHECK(ee.finger_limits().empty());  // no gripper of its own
}

TEST_CASE("the UR5's meshes are what the planner's checker collides: a box inside the upper arm, one beside it") {
  if (!have_robots()) return;
  const ArmModel arm = ArmModel::from_urdf(kUr5, "tool0", {kRobots});
  ezs::planner::Joints q(6);
  q << 0, -1.57, 0, -1.57, 0, 0;  // the upper arm and the forearm straight up
  const std::vector<Eigen::Isometry3d> frames = arm.link_frames(q);
  std::size_t upper = 0;
  while (arm.links()[upper].name != "upper_arm_link") ++upper;
  const auto& shape = arm.links()[upper].shapes.front();
  // A 10 cm cube at the centre of the upper arm's mesh (a triangle mesh is a surface: the cube crosses it), and
  // the same cube 40 cm to the side.
  const Eigen::Vector3d centre = frames[upper] * shape.origin * ((shape.mesh->min + shape.mesh->max) / 2);
  auto scene_with_box_at = [](const Eigen::Vector3d& at) {
    ezs::sim::SceneSpec scene;
    ezs::planner::Shape box;
    box.size = Eigen::Vector3d(0.1, 0.1, 0.1);
    box.origin.translation() = at;
    scene.objects.push_back({"box", box, 0.0, "box"});
    return scene;
  };
  const auto inside = scene_with_box_at(centre);
  const auto beside = scene_with_box_at(centre + Eigen::Vector3d(0.4, 0.4, 0));
  const ezs::sim::OdeCollisionChecker hit(arm, inside), miss(arm, beside);
  CHECK(hit.in_collision(q));
  CHECK(hit.describe(q).find("upper_arm_link") != std::string::npos);
  CHECK_FALSE(miss.in_collision(q));
}

TEST_CASE("the gripper mounts out of the flange on any tip frame: ee_link (x out) as tool0 (z out)") {
  if (!have_robots()) return;
  ArmModel on_tool0 = ArmModel::from_urdf(kUr5, "tool0", {kRobots});
  ArmModel on_ee_link = ArmModel::from_urdf(kUr5, "ee_link", {kRobots});
  CHECK(on_tool0.flange_mounting() == Eigen::Matrix3d::Identity());  // z out of the flange: unturned
  CHECK(on_ee_link.flange_mounting().col(2).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  on_tool0.mount_parallel_gripper();
  on_ee_link.mount_parallel_gripper();
  ezs::planner::Joints q(6);
  q << 0.3, -1.2, 1.4, -1.8, -1.57, 0.2;
  // The two frames are one point of the flange: the tool centre point is where it is on tool0, 8 cm out, and
  // the gripper approaches along the same axis.
  CHECK((on_ee_link.fk(q).translation() - on_tool0.fk(q).translation()).norm() < 1e-9);
  CHECK((on_ee_link.fk(q).linear().col(2) - on_tool0.fk(q).linear().col(2)).norm() < 1e-9);
  // Along ee_link's z the fingers pointed sideways, into the wrist: "ezs_finger_right touches wrist_2_link".
  const ezs::sim::OdeCollisionChecker checker(on_ee_link, {});
  CHECK_FALSE(checker.in_collision(q));
}

TEST_CASE("a collision mesh not on the package path is an error with the URDF's line, ROS_PACKAGE_PATH is read") {
  if (!have_robots()) return;
  CHECK(load_error(kUr5, {}) ==
        kUr5 +
            ":52: error: link 'base_link': collision mesh "
            "'package://example-robot-data/robots/ur_description/meshes/ur5/collision/base.stl' not found (on the "
            "package path: --package-path DIR, ROS_PACKAGE_PATH)");
  ::setenv("ROS_PACKAGE_PATH", ("/nonexistent::" + kRobots + ":").c_str(), 1);
  CHECK(ezs::planner::ros_package_path() == std::vector<std::string>{"/nonexistent", kRobots});
  ::unsetenv("ROS_PACKAGE_PATH");
  CHECK(ezs::planner::ros_package_path().empty());
}

TEST_CASE("a URDF's lines past 65,535 are the lines written (libxml2 keeps 16 bits of a line in its nodes)") {
  if (!have_robots()) return;
  std::ifstream in(kUr5);
  std::string declaration;
  std::getline(in, declaration);
  std::ostringstream rest;
  rest << in.rdbuf();
  std::string text = declaration + "\n";
  for (int i = 0; i < 70000; ++i) text += "<!-- a comment -->\n";
  const std::string path = (std::filesystem::temp_directory_path() / "ezs_ur5_long.urdf").string();
  std::ofstream(path) << text << rest.str();
  const std::string error = load_error(path, {});
  std::filesystem::remove(path);
  CHECK(error == path +
                     ":70052: error: link 'base_link': collision mesh "
                     "'package://example-robot-data/robots/ur_description/meshes/ur5/collision/base.stl' not found (on "
                     "the package path: --package-path DIR, ROS_PACKAGE_PATH)");
}

TEST_CASE("a URDF urdfdom refuses: the error says why and where, and urdfdom's log goes back to whoever had it") {
  const auto refusal = [](const std::string& name, const std::string& text) {
    const std::string path = (std::filesystem::temp_directory_path() / name).string();
    std::ofstream(path) << text;
    const std::string error = load_error(path, {});
    std::filesystem::remove(path);
    return error.substr(path.size());
  };
  console_bridge::OutputHandler* const before = console_bridge::getOutputHandler();
  // urdfdom keeps no lines: the line is that of the element its message names (the second of one name).
  CHECK(refusal("ezs_two_links.urdf", "<robot name=\"r\">\n<link name=\"a\"/>\n<link name=\"a\"/>\n</robot>") ==
        ":3: error: not a valid URDF robot description: link 'a' is not unique");
  CHECK(refusal("ezs_no_limits.urdf",
                "<robot name=\"r\">\n<link name=\"a\"/>\n<link name=\"b\"/>\n<joint name=\"j\" type=\"revolute\">"
                "<parent link=\"a\"/><child link=\"b\"/></joint>\n</robot>") ==
        ":4: error: not a valid URDF robot description: Joint [j] is of type REVOLUTE but it does not specify limits");
  // A message that names no element of the file: the file alone.
  CHECK(refusal("ezs_no_name.urdf", "<robot>\n<link name=\"a\"/>\n</robot>") ==
        ": error: not a valid URDF robot description: No name given for the robot");
  // Not XML: libxml2's line and reason, before urdfdom reads it.
  CHECK(refusal("ezs_not_xml.urdf", "<robot name=\"r\">\n<link name=\"a\"/>\n<link name=\"b\" <\n</robot>") ==
        ":3: error: not well-formed XML: error parsing attribute name");
  CHECK(console_bridge::getOutputHandler() == before);
}

TEST_CASE("a xacro file is named as one, at its first element or expression of xacro's, with how to expand it") {
  const auto refusal = [](const std::string& text) {
    const std::string path = (std::filesystem::temp_directory_path() / "ezs_arm.urdf.xacro").string();
    std::ofstream(path) << text;
    const std::string error = load_error(path);
    std::filesystem::remove(path);
    return error.substr(path.size());
  };
  // urdfdom read it as a URDF and said "child link [${prefix}base_link] of joint [world_joint] not found".
  CHECK(refusal("<robot xmlns:xacro=\"http://www.ros.org/wiki/xacro\" name=\"ur5\">\n<link name=\"world\"/>\n"
                "<xacro:include filename=\"$(find ur_description)/urdf/ur5.urdf.xacro\"/>\n</robot>") ==
        ":3: error: a xacro file (<xacro:include>), not a URDF yet: expand it first (xacro ezs_arm.urdf.xacro > "
        "robot.urdf, ROS's xacro package)");
  CHECK(refusal("<robot name=\"r\">\n<link name=\"a\"/>\n<joint name=\"j\" type=\"fixed\">\n"
                "<origin rpy=\"0 ${pi/2} 0\"/><parent link=\"a\"/><child link=\"b\"/></joint>\n</robot>") ==
        ":4: error: a xacro file (origin rpy=\"0 ${pi/2} 0\"), not a URDF yet: expand it first (xacro "
        "ezs_arm.urdf.xacro > robot.urdf, ROS's xacro package)");
}

TEST_CASE("resources: package://, file:// and relative paths, no climbing out of a package") {
  if (!have_robots()) return;
  const std::string stl = "example-robot-data/robots/ur_description/meshes/ur5/collision/base.stl";
  CHECK(ezs::planner::resolve_resource("package://" + stl, "/", {"/nonexistent", kRobots}) == kRobots + "/" + stl);
  CHECK(ezs::planner::resolve_resource("file://" + kRobots + "/" + stl, "/", {}) == kRobots + "/" + stl);
  CHECK(ezs::planner::resolve_resource(stl, kRobots, {}) == kRobots + "/" + stl);
  CHECK_FALSE(
      ezs::planner::resolve_resource("package://example-robot-data/../example-robot-data/LICENSE", "/", {kRobots})
          .has_value());
  CHECK_FALSE(ezs::planner::resolve_resource("package://missing/x.stl", "/", {kRobots}).has_value());
}

TEST_CASE("COLLADA collision meshes: the UR5 with its visual .dae meshes as collision geometry matches the STL one") {
  if (!have_robots()) return;
  std::ifstream in(kUr5);
  std::ostringstream text;
  text << in.rdbuf();
  std::string urdf = text.str();
  // Every collision mesh reference becomes the link's visual COLLADA mesh.
  for (std::size_t at; (at = urdf.find("/collision/")) != std::string::npos;) urdf.replace(at, 11, "/visual/");
  for (std::size_t at; (at = urdf.find(".stl")) != std::string::npos;) urdf.replace(at, 4, ".dae");
  const std::string path = (std::filesystem::temp_directory_path() / "ezs_ur5_dae.urdf").string();
  std::ofstream(path) << urdf;
  const ArmModel dae = ArmModel::from_urdf(path, "tool0", {kRobots});
  const ArmModel stl = ArmModel::from_urdf(kUr5, "tool0", {kRobots});
  std::filesystem::remove(path);
  int meshes = 0;
  for (std::size_t l = 0; l < stl.links().size(); ++l)
    for (std::size_t s = 0; s < stl.links()[l].shapes.size(); ++s) {
      const auto& a = stl.links()[l].shapes[s];
      const auto& b = dae.links()[l].shapes[s];
      if (a.kind != ezs::planner::Shape::Kind::mesh) continue;
      CAPTURE(stl.links()[l].name);
      REQUIRE(b.kind == ezs::planner::Shape::Kind::mesh);
      // The same link, drawn finer: the boxes agree to 1 cm (COLLADA's <unit> applied), more triangles.
      CHECK((a.mesh->min - b.mesh->min).norm() < 0.01);
      CHECK((a.mesh->max - b.mesh->max).norm() < 0.01);
      CHECK(b.mesh->triangles.size() > a.mesh->triangles.size());
      ++meshes;
    }
  CHECK(meshes == 7);
}

TEST_CASE("a link three below the chain (a camera on a mast's mount) is read: the planner's checker collides it") {
  // base_link -> mast -> mount -> camera, a 12 cm box about the tcp with every joint at 0. Only two
  // links below the chain were read: the checker did not know the camera.
  const ArmModel demo = ArmModel::from_urdf(EZS_ARM_URDF);
  const Eigen::Vector3d tcp = demo.fk(demo.zero()).translation();
  const auto number = [](double v) { return std::to_string(v); };
  const ezs_test::EditedArm edited("camera_mast", [&](std::string& urdf) {
    ezs_test::add_before_tcp_joint(
        urdf,
        "<joint name=\"mast_joint\" type=\"fixed\"><parent link=\"base_link\"/><child link=\"mast\"/>"
        "<origin xyz=\"" +
            number(tcp.x()) + " " + number(tcp.y()) +
            " 0\"/></joint>\n<link name=\"mast\"/>\n"
            "<joint name=\"mount_joint\" type=\"fixed\"><parent link=\"mast\"/><child link=\"mount\"/>"
            "<origin xyz=\"0 0 " +
            number(tcp.z()) +
            "\"/></joint>\n<link name=\"mount\"/>\n"
            "<joint name=\"camera_joint\" type=\"fixed\"><parent link=\"mount\"/><child link=\"camera\"/></joint>\n"
            "<link name=\"camera\"><collision><geometry><box size=\"0.12 0.12 "
            "0.12\"/></geometry></collision></link>\n");
  });
  const ArmModel arm = ArmModel::from_urdf(edited.path, "tcp");
  CHECK(arm.warnings().empty());
  const ezs::sim::OdeCollisionChecker checker(arm, {});
  CHECK(checker.in_collision(arm.zero()));
  CHECK(checker.describe(arm.zero()) == "finger_right touches camera");
}

TEST_CASE("without --tip, a fingertip of turning finger joints is no tip: the chain of 6 revolute joints is") {
  // A finger of two revolute joints off tool0 (as a Robotiq's): its tip's chain has 8 revolute joints, the most,
  // and the URDF was refused ("has 8 revolute joints; ezskiros plans for 6 or 7").
  const auto joint = [](const std::string& name, const std::string& parent) {
    return "<joint name=\"" + name + "_joint\" type=\"revolute\"><parent link=\"" + parent + "\"/><child link=\"" +
           name +
           "\"/><origin xyz=\"0 0.03 0.05\"/><axis xyz=\"1 0 0\"/>"
           "<limit lower=\"0\" upper=\"0.8\" effort=\"10\" velocity=\"1\"/></joint>\n<link name=\"" +
           name + "\"/>\n";
  };
  const ezs_test::EditedArm edited("turning_finger", [&](std::string& urdf) {
    ezs_test::add_before_tcp_joint(urdf, joint("knuckle", "tool0") + joint("fingertip", "knuckle"));
  });
  const ArmModel arm = ArmModel::from_urdf(edited.path);
  CHECK(arm.links()[static_cast<std::size_t>(arm.tip_link())].name == "tcp");
  CHECK(arm.dof() == 6);
  REQUIRE(arm.warnings().size() == 2);
  CHECK(arm.warnings()[0] == edited.path +
                                 ": joint 'knuckle_joint' off the chain to 'tcp' turns; it is held fixed (ezskiros "
                                 "drives sliding fingers)");
}
