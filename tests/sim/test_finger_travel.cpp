// A URDF's own fingers open as far as their joints' limits allow: closed at the lower limit, open at the upper one
// (ArmModel::finger_travel). Before, every finger opened 4 cm from its joint's zero whatever its limits said: a
// finger limited to 1-3 cm started the simulation 1 cm past its upper limit and closed 1 cm short of its lower one.
#include <doctest/doctest.h>

#include <cmath>
#include <optional>
#include <random>
#include <string>

#include "edited_arm.hpp"
#include "ezskiros/planner/arm_model.hpp"
#include "ezskiros/sim/sim_world.hpp"
#include "workcell.hpp"

using ezs::planner::ArmModel;
using ezs_test::add_before_tcp_joint;
using ezs_test::EditedArm;
using ezs_test::load_error;
using ezs_test::replace;

namespace {

const std::string kFingerLimit = R"(<limit lower="0" upper="0.04" effort="40" velocity="0.1"/>)";

/// The demo arm with the left finger's limits `left` and the right one's `right` (each found by its axis).
EditedArm arm_with_fingers(const std::string& name, const std::string& left, const std::string& right) {
  return EditedArm(name, [&](std::string& urdf) {
    replace(urdf,
            R"(<axis xyz="1 0 0"/>)"
            "\n    " +
                kFingerLimit,
            R"(<axis xyz="1 0 0"/>)"
            "\n    " +
                left);
    replace(urdf,
            R"(<axis xyz="-1 0 0"/>)"
            "\n    " +
                kFingerLimit,
            R"(<axis xyz="-1 0 0"/>)"
            "\n    " +
                right);
  });
}

std::size_t link_named(const ArmModel& arm, const std::string& name) {
  for (std::size_t i = 0; i < arm.links().size(); ++i)
    if (arm.links()[i].name == name) return i;
  FAIL("no link " << name);
  return 0;
}

/// Where the simulation has link `name` in its parent's frame.
Eigen::Vector3d sim_in_parent(const ezs::sim::SimWorld& world, const ArmModel& arm, const std::string& name) {
  const std::size_t l = link_named(arm, name);
  const auto parent = world.link_pose(static_cast<std::size_t>(arm.links()[l].parent));
  const auto self = world.link_pose(l);
  REQUIRE(parent.has_value());
  REQUIRE(self.has_value());
  return (parent->inverse() * *self).translation();
}

/// Within 1 mm: a simulated finger stops within that of its target.
bool near(double value, double expected) {
  return std::abs(value - expected) < 1e-3;
}

}  // namespace

TEST_CASE("fingers limited to 1-3 cm open 2 cm: the planner and the simulation keep each within its limits") {
  const EditedArm edited =
      arm_with_fingers("fingers_1_3", R"(<limit lower="0.01" upper="0.03" effort="40" velocity="0.1"/>)",
                       R"(<limit lower="0.01" upper="0.03" effort="40" velocity="0.1"/>)");
  const ArmModel arm = ArmModel::from_urdf(edited.path);
  CHECK(arm.warnings().empty());
  CHECK(arm.finger_travel() == doctest::Approx(0.02));
  // The planner's frames: the finger joint at its lower limit closed, at its upper one open (origin x 0.005).
  const std::size_t left = link_named(arm, "finger_left");
  const std::size_t tool = static_cast<std::size_t>(arm.links()[left].parent);
  const auto in_tool = [&](double opening) {
    const auto frames = arm.link_frames(arm.zero(), opening);
    return (frames[tool].inverse() * frames[left]).translation().x();
  };
  CHECK(in_tool(0) == doctest::Approx(0.015));
  CHECK(in_tool(0.02) == doctest::Approx(0.035));
  // The simulation starts open, at the upper limit, and closes to the lower one.
  ezs::sim::SimWorld world(arm, {}, arm.zero());
  CHECK(world.gripper_opening() == doctest::Approx(0.02));
  CHECK(near(sim_in_parent(world, arm, "finger_left").x(), 0.035));
  CHECK(near(sim_in_parent(world, arm, "finger_right").x(), -0.035));
  world.set_gripper(0);
  CHECK(world.closing());
  world.run_for(1.0);  // run_until_idle stops within 2 mm of the target
  CHECK(near(world.gripper_opening(), 0));
  CHECK(near(sim_in_parent(world, arm, "finger_left").x(), 0.015));
  CHECK(near(sim_in_parent(world, arm, "finger_right").x(), -0.015));
  // Told to open past its travel, it opens as far as the limits allow.
  world.set_gripper(0.04);
  CHECK_FALSE(world.closing());
  world.run_for(1.0);
  CHECK(near(world.gripper_opening(), 0.02));
  CHECK(near(sim_in_parent(world, arm, "finger_left").x(), 0.035));
}

TEST_CASE("fingers of different travels open as far as the shorter one, with a warning naming both") {
  const EditedArm edited =
      arm_with_fingers("fingers_4_3", kFingerLimit, R"(<limit lower="0" upper="0.03" effort="40" velocity="0.1"/>)");
  const ArmModel arm = ArmModel::from_urdf(edited.path);
  CHECK(arm.finger_travel() == doctest::Approx(0.03));
  REQUIRE(arm.warnings().size() == 1);
  CHECK(arm.warnings()[0] == edited.path +
                                 ": finger joint 'finger_left_joint' travels 0.04 m and 'finger_right_joint' 0.03 m; "
                                 "every finger opens 0.03 m");
}

TEST_CASE("a finger whose lower and upper limits are one value cannot open: refused with the limit's line") {
  const EditedArm edited =
      arm_with_fingers("fingers_0_0", kFingerLimit, R"(<limit lower="0" upper="0" effort="40" velocity="0.1"/>)");
  CHECK(load_error(edited.path) == edited.path +
                                       ":84: error: joint 'finger_right_joint': limit lower=\"0\" upper=\"0\": a "
                                       "finger that cannot open (a finger opens from its lower limit, closed, to its "
                                       "upper limit)");
}

TEST_CASE("ezskiros's own gripper, mounted on an arm without fingers, opens planner::kFingerOpen") {
  const EditedArm edited("fingerless", [](std::string& urdf) {
    replace(urdf, R"(<joint name="finger_left_joint" type="prismatic">)",
            R"(<joint name="finger_left_joint" type="fixed">)");
    replace(urdf, R"(<joint name="finger_right_joint" type="prismatic">)",
            R"(<joint name="finger_right_joint" type="fixed">)");
  });
  ArmModel arm = ArmModel::from_urdf(edited.path, "tcp");
  CHECK(arm.finger_limits().empty());
  CHECK(arm.finger_travel() == 0);
  arm.mount_parallel_gripper();
  CHECK(arm.finger_travel() == ezs::planner::kFingerOpen);
}

TEST_CASE("fingers move no faster than their joints' velocity limits") {
  // 2 cm/s instead of the demo arm's 10: told to close, in 0.2 s of simulated time they close 4 mm (20 mm at 10);
  // after 3 s, all the way. (The arm settles first: as the simulation starts, the arm's own jolt moves the fingers
  // a few millimetres.)
  const std::string slow = R"(<limit lower="0" upper="0.04" effort="40" velocity="0.02"/>)";
  const EditedArm edited = arm_with_fingers("fingers_slow", slow, slow);
  const ArmModel arm = ArmModel::from_urdf(edited.path);
  ezs::sim::SimWorld world(arm, {}, arm.zero());
  world.run_for(1.0);
  const double open = world.gripper_opening();
  CHECK(near(open, 0.04));
  world.set_gripper(0);
  world.run_for(0.2);
  CHECK(std::abs(open - world.gripper_opening() - 0.004) < 4e-4);
  world.run_for(3.0);
  CHECK(near(world.gripper_opening(), 0));
}

namespace {
/// A finger of the demo arm's kind on tool0, 6.5 cm out, sliding along `axis` ("0 1 0"), its pad on that side.
std::string finger(const std::string& name, const std::string& axis, const std::string& pad) {
  return "<joint name=\"" + name + "_joint\" type=\"prismatic\"><parent link=\"tool0\"/><child link=\"" + name +
         "\"/><origin xyz=\"" + pad + "\" rpy=\"0 0 0\"/><axis xyz=\"" + axis +
         "\"/><limit lower=\"0\" upper=\"0.04\" effort=\"40\" velocity=\"0.1\"/></joint>\n<link name=\"" + name +
         "\"><inertial><mass value=\"0.05\"/><inertia ixx=\"0.00001\" iyy=\"0.00001\" izz=\"0.00001\" ixy=\"0\" "
         "ixz=\"0\" iyz=\"0\"/></inertial><collision><origin xyz=\"" +
         pad.substr(0, pad.rfind(' ')) +
         " 0\"/><geometry><box size=\"0.02 0.01 0.05\"/></geometry></collision></link>\n";
}
}  // namespace

TEST_CASE("a gripper of four fingers holds the cup once all four touch it") {
  // Two more fingers across the demo arm's two, closing along the tool's y. With the contacts of exactly two
  // fingers asked for (a mask of 3), all four touching (15) never held anything.
  const EditedArm edited("fingers_four", [](std::string& urdf) {
    add_before_tcp_joint(
        urdf, finger("finger_front", "0 1 0", "0 0.005 0.065") + finger("finger_back", "0 -1 0", "0 -0.005 0.065"));
  });
  const ArmModel arm = ArmModel::from_urdf(edited.path);
  REQUIRE(arm.finger_limits().size() == 4);
  std::mt19937_64 rng(7);
  const auto grasp = arm.ik(ezs_test::down_at(0.45, 0.3, 0.07), ezs_test::home(), rng, 40);
  REQUIRE(grasp.q.has_value());
  ezs::sim::SimWorld world(arm, ezs_test::workcell(), *grasp.q);
  world.run_for(0.5);  // the cup settles between the open fingers
  world.set_gripper(0);
  world.run_until_idle(3.0);
  CHECK(world.held() == std::optional<std::string>("cup"));
  CHECK(world.gripper_opening() > 0.02);  // the fingers stopped on the cup (0.06 wide)
}

TEST_CASE("more than planner::kMaxFingers finger joints are refused at the one past the limit") {
  // urdfdom orders a link's children by their joints' names: the seven extra_* come before finger_left and
  // finger_right, and finger_right is the ninth.
  const EditedArm edited("fingers_nine", [](std::string& urdf) {
    std::string extra;
    for (int k = 1; k <= 7; ++k) extra += finger("extra_" + std::to_string(k), "0 0 1", "0 0 0.065");
    add_before_tcp_joint(urdf, extra);
  });
  CHECK(load_error(edited.path) == edited.path +
                                       ":81: error: joint 'finger_right_joint': more than 8 finger joints (sliding "
                                       "joints off the chain); ezskiros drives at most 8");
}

TEST_CASE("fingers three links below the flange (an adapter plate, a gripper base) are the gripper") {
  // tool0 -> adapter -> hand -> the two fingers, the plate and the base at the flange: the same frames as the
  // demo arm's. Only two links below the chain were read, and the fingers were dropped (and ezskiros's own
  // gripper mounted instead).
  const EditedArm edited("fingers_deep", [](std::string& urdf) {
    replace(urdf, R"(<parent link="tool0"/><child link="finger_left"/>)",
            R"(<parent link="hand"/><child link="finger_left"/>)");
    replace(urdf, R"(<parent link="tool0"/><child link="finger_right"/>)",
            R"(<parent link="hand"/><child link="finger_right"/>)");
    add_before_tcp_joint(
        urdf,
        "<joint name=\"adapter_joint\" type=\"fixed\"><parent link=\"tool0\"/><child link=\"adapter\"/></joint>\n"
        "<link name=\"adapter\"/>\n"
        "<joint name=\"hand_joint\" type=\"fixed\"><parent link=\"adapter\"/><child link=\"hand\"/></joint>\n"
        "<link name=\"hand\"/>\n");
  });
  const ArmModel demo = ArmModel::from_urdf(EZS_ARM_URDF);
  const ArmModel deep = ArmModel::from_urdf(edited.path, "tcp");
  REQUIRE(deep.finger_limits().size() == 2);
  CHECK(deep.finger_limits()[0].name == "finger_left_joint");
  CHECK(deep.finger_limits()[1].name == "finger_right_joint");
  CHECK(deep.warnings().empty());
  const auto frames = deep.link_frames(deep.zero(), 0.03);
  const auto demo_frames = demo.link_frames(demo.zero(), 0.03);
  for (const std::string name : {"finger_left", "finger_right"})
    CHECK(frames[link_named(deep, name)].isApprox(demo_frames[link_named(demo, name)], 1e-12));
}

TEST_CASE("a sliding joint off the chain that the tool does not carry is held fixed, not a finger") {
  // A lift beside the arm's base, sliding up: it is no finger of the gripper.
  const EditedArm edited("lift_at_base", [](std::string& urdf) {
    add_before_tcp_joint(
        urdf,
        "<joint name=\"lift_joint\" type=\"prismatic\"><parent link=\"base_link\"/><child link=\"lift\"/>"
        "<origin xyz=\"-0.3 0 0\"/><axis xyz=\"0 0 1\"/>"
        "<limit lower=\"0\" upper=\"0.5\" effort=\"100\" velocity=\"0.1\"/></joint>\n"
        "<link name=\"lift\"><collision><geometry><box size=\"0.1 0.1 0.1\"/></geometry></collision></link>\n");
  });
  const ArmModel arm = ArmModel::from_urdf(edited.path, "tcp");
  CHECK(arm.finger_limits().size() == 2);
  CHECK(arm.links()[link_named(arm, "lift")].finger == -1);
  REQUIRE(arm.warnings().size() == 1);
  CHECK(arm.warnings()[0] ==
        edited.path + ": joint 'lift_joint' off the chain to 'tcp' does not move with the tool; it is held fixed");
}
