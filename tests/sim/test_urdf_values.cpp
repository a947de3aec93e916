// A URDF's values against what the planner and the simulation can use (planner/src/urdf_values.cpp): each edit
// of the demo arm below made ODE abort (a zero axis, a negative box, a far origin, a 1e300 kg link), timed a
// motion for ever (a velocity of 0) or sampled outside the limits (lower above upper); now each is refused with
// the URDF's line, before anything is planned or simulated.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "edited_arm.hpp"
#include "ezskiros/planner/arm_model.hpp"
#include "ezskiros/planner/trajectory.hpp"
#include "ezskiros/sim/sim_world.hpp"
#include "workcell.hpp"

using ezs::planner::ArmModel;
using ezs_test::EditedArm;
using ezs_test::load_error;
using ezs_test::replace;

namespace {

/// The error the demo arm is refused with once `from` (its first occurrence) is `to`, without the file's name.
std::string refusal(const std::string& from, const std::string& to) {
  const EditedArm arm("values", [&](std::string& urdf) { replace(urdf, from, to); });
  const std::string error = load_error(arm.path);
  return error.rfind(arm.path, 0) == 0 ? error.substr(arm.path.size()) : error;
}

/// The demo arm edited by `at_limit` is read; edited by `past_limit`, refused with `refusal` after its file's name.
template <class Edit>
void check_limit(const std::string& name, const Edit& at_limit, const Edit& past_limit, const std::string& refusal) {
  const EditedArm at(name + "_at_limit", at_limit);
  CHECK(load_error(at.path).empty());
  const EditedArm past(name + "_past_limit", past_limit);
  CHECK(load_error(past.path) == past.path + refusal);
}

const std::string kPanLimit = R"(<limit lower="-3.14159" upper="3.14159" effort="150" velocity="3.15"/>)";

}  // namespace

TEST_CASE("a joint the arm moves: its axis is a direction and its limits are ones it can move within") {
  CHECK(refusal(R"(<axis xyz="0 0 1"/>)", R"(<axis xyz="0 0 0"/>)") ==
        ":12: error: joint 'shoulder_pan_joint': axis xyz=\"0 0 0\" is no direction: the joint turns about its axis");
  CHECK(refusal(R"(<axis xyz="1 0 0"/>)", R"(<axis xyz="0 0 0"/>)") ==
        ":74: error: joint 'finger_left_joint': axis xyz=\"0 0 0\" is no direction: the joint slides along its axis");
  CHECK(refusal(kPanLimit, R"(<limit lower="-3.14159" upper="3.14159" effort="150" velocity="0"/>)") ==
        ":13: error: joint 'shoulder_pan_joint': limit velocity=\"0\" is not positive: the joint could never move");
  CHECK(refusal(kPanLimit, R"(<limit lower="-3.14159" upper="3.14159" effort="150" velocity="-1"/>)") ==
        ":13: error: joint 'shoulder_pan_joint': limit velocity=\"-1\" is not positive: the joint could never move");
  CHECK(refusal(kPanLimit, R"(<limit lower="-3.14159" upper="3.14159" effort="0" velocity="3.15"/>)") ==
        ":13: error: joint 'shoulder_pan_joint': limit effort=\"0\" is not positive: its motor could not move it");
  CHECK(refusal(kPanLimit, R"(<limit lower="3" upper="-3" effort="150" velocity="3.15"/>)") ==
        ":13: error: joint 'shoulder_pan_joint': limit lower=\"3\" is above upper=\"-3\"");
  CHECK(refusal(kPanLimit, R"(<limit lower="-1e300" upper="3.14159" effort="150" velocity="3.15"/>)") ==
        ":13: error: joint 'shoulder_pan_joint': limit -1e+300 is more than 10000 rad from the joint's zero");
  CHECK(refusal(R"(<limit lower="0" upper="0.04" effort="40" velocity="0.1"/>)",
                R"(<limit lower="0.04" upper="0" effort="40" velocity="0.1"/>)") ==
        ":75: error: joint 'finger_left_joint': limit lower=\"0.04\" is above upper=\"0\"");
}

TEST_CASE("a continuous joint without <limit>: refused, nothing would time its motions or drive its motor") {
  CHECK(refusal(R"(<joint name="shoulder_pan_joint" type="revolute">)",
                R"(<joint name="shoulder_pan_joint" type="continuous">)") == "");  // with its <limit>: read
  const EditedArm arm("continuous", [](std::string& urdf) {
    replace(urdf, R"(<joint name="shoulder_pan_joint" type="revolute">)",
            R"(<joint name="shoulder_pan_joint" type="continuous">)");
    replace(urdf, kPanLimit, "");
  });
  CHECK(load_error(arm.path) == arm.path +
                                    ":10: error: joint 'shoulder_pan_joint' has no <limit effort=\"...\" "
                                    "velocity=\"...\"/>: the planner times each motion by the joints' velocity "
                                    "limits, and the simulated motor pushes with the effort");
}

TEST_CASE("a joint held fixed (a turning one off the chain to the tip named) is not asked for an axis") {
  const EditedArm arm("fixed_turning", [](std::string& urdf) {
    replace(urdf, R"(<joint name="finger_left_joint" type="prismatic">)",
            R"(<joint name="finger_left_joint" type="revolute">)");
    replace(urdf, R"(<axis xyz="1 0 0"/>)", R"(<axis xyz="0 0 0"/>)");
  });
  const ArmModel model = ArmModel::from_urdf(arm.path, "tcp");
  CHECK(model.finger_limits().size() == 1);
  REQUIRE(model.warnings().size() == 1);
  CHECK(model.warnings()[0] == arm.path +
                                   ": joint 'finger_left_joint' off the chain to 'tcp' turns; it is held fixed "
                                   "(ezskiros drives sliding fingers)");
}

TEST_CASE("masses, inertias and collision sizes within what the simulation holds, each refused with its line") {
  CHECK(refusal(R"(<mass value="4.0"/>)", R"(<mass value="-4"/>)") ==
        ":7: error: link 'base_link': mass value=\"-4\": a link weighs from 0 to 10000 kg (what the simulation "
        "holds)");
  CHECK(refusal(R"(<mass value="3.7"/>)", R"(<mass value="1e300"/>)") ==
        ":16: error: link 'shoulder_link': mass value=\"1e+300\": a link weighs from 0 to 10000 kg (what the "
        "simulation holds)");
  CHECK(refusal(R"(<mass value="3.7"/><inertia ixx="0.0103")", R"(<mass value="3.7"/><inertia ixx="1e308")") ==
        ":16: error: link 'shoulder_link': inertia ixx=\"1e+308\": an entry is within 1e+08 kg m^2 (what the "
        "simulation holds)");
  CHECK(refusal(R"(<box size="0.10 0.04 0.04"/>)", R"(<box size="-0.1 0.04 0.04"/>)") ==
        ":70: error: link 'tool0': collision box size=\"-0.1 0.04 0.04\": sizes are from 0.0001 to 100 m (what the "
        "simulation holds)");
  CHECK(refusal(R"(<cylinder radius="0.06" length="0.12"/>)", R"(<cylinder radius="0" length="0.12"/>)") ==
        ":17: error: link 'shoulder_link': collision cylinder radius=\"0\" length=\"0.12\": sizes are from 0.0001 "
        "to 100 m (what the simulation holds)");
  CHECK(refusal(R"(<cylinder radius="0.06" length="0.12"/>)", R"(<sphere radius="1000"/>)") ==
        ":17: error: link 'shoulder_link': collision sphere radius=\"1000\": sizes are from 0.0001 to 100 m (what "
        "the simulation holds)");
  // A link without mass is a frame: read (the simulation gives it a small solid's).
  CHECK(refusal(R"(<mass value="4.0"/>)", R"(<mass value="0"/>)") == "");
}

TEST_CASE("origins within 10 km of the parent's frame: a joint's, an inertial's, a collision's") {
  CHECK(refusal(R"(<origin xyz="0 0.13585 0")", R"(<origin xyz="0 1e300 0")") ==
        ":21: error: joint 'shoulder_lift_joint': origin xyz=\"0 1e+300 0\": a position is more than 10000 m from "
        "the parent's frame (what the simulation holds)");
  CHECK(refusal(R"(<origin xyz="0 0 0.04"/><inertia)", R"(<origin xyz="0 0 2e4"/><inertia)") ==
        ":7: error: link 'base_link': inertial origin xyz=\"0 0 20000\": a position is more than 10000 m from the "
        "parent's frame (what the simulation holds)");
  CHECK(refusal(R"(<collision><origin xyz="0 0.02 0"/>)", R"(<collision><origin xyz="0 -1e5 0"/>)") ==
        ":17: error: link 'shoulder_link': collision origin xyz=\"0 -100000 0\": a position is more than 10000 m "
        "from the parent's frame (what the simulation holds)");
}

TEST_CASE("a joint axis not of unit length is read as its direction, as ROS's KDL parser reads it") {
  const EditedArm arm("long_axes", [](std::string& urdf) {
    replace(urdf, R"(<axis xyz="0 0 1"/>)", R"(<axis xyz="0 0 2.5"/>)");
    replace(urdf, R"(<axis xyz="0 1 0"/>)", R"(<axis xyz="0 0.001 0"/>)");
  });
  const ArmModel scaled = ArmModel::from_urdf(arm.path);
  const ArmModel unit = ArmModel::from_urdf(EZS_ARM_URDF);
  CHECK(scaled.links()[1].axis == unit.links()[1].axis);
  CHECK(scaled.links()[2].axis == unit.links()[2].axis);
  const auto q = ezs_test::home();
  CHECK((scaled.fk(q).matrix() - unit.fk(q).matrix()).norm() < 1e-12);
}

TEST_CASE("collision meshes: a scale of 0, a mesh over 100 m across as scaled or one not usable, at the mesh's line") {
  const auto dir = std::filesystem::temp_directory_path();
  std::ofstream(dir / "ezs_triangle.stl") << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                                             "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
  const std::string cylinder = R"(<cylinder radius="0.075" length="0.08"/>)";
  CHECK(refusal(cylinder, R"(<mesh filename="ezs_triangle.stl" scale="0.1 0.1 0.1"/>)") == "");
  CHECK(refusal(cylinder, R"(<mesh filename="ezs_triangle.stl" scale="0 1 1"/>)") ==
        ":8: error: link 'base_link': collision mesh scale=\"0 1 1\": a scale of 0 flattens it");
  CHECK(refusal(cylinder, R"(<mesh filename="ezs_triangle.stl" scale="150 1 1"/>)") ==
        ":8: error: link 'base_link': collision mesh 'ezs_triangle.stl' is 150 m across as scaled: sizes are up to "
        "100 m (what the simulation holds)");
  // A mesh file that cannot be used: its own error, at the line of the URDF's reference to it.
  std::ofstream(dir / "ezs_nan.obj") << "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n";
  CHECK(refusal(cylinder, R"(<mesh filename="ezs_nan.obj"/>)") ==
        ":8: error: link 'base_link': collision mesh 'ezs_nan.obj': " + (dir / "ezs_nan.obj").string() +
            ": vertex 1 of mesh 0 is not a finite point");
  std::filesystem::remove(dir / "ezs_triangle.stl");
  std::filesystem::remove(dir / "ezs_nan.obj");
}

TEST_CASE("a robot description of more than 10,000 links is refused at its root element") {
  const auto with_links = [](int extra) {
    return [extra](std::string& urdf) {
      std::string links;
      for (int i = 0; i < extra; ++i)
        links += "<link name=\"x" + std::to_string(i) + "\"/><joint name=\"xj" + std::to_string(i) +
                 "\" type=\"fixed\"><parent link=\"base_link\"/><child link=\"x" + std::to_string(i) + "\"/></joint>\n";
      replace(urdf, "</robot>", links + "</robot>");
    };
  };
  // The demo arm has 11 links: 9,989 more are at the limit, and read.
  check_limit("links", with_links(9989), with_links(9990),
              ":5: error: a robot description of 10001 links; the limit is 10000 (docs/hardening.md, \"Limits\")");
}

TEST_CASE("joints that are no tree (a joint whose parent is its child, a loop) are refused at the joint closing it") {
  // Every walk towards the root went round for ever (fuzz_urdf found it in seconds).
  CHECK(refusal(R"(<parent link="wrist_1_link"/><child link="wrist_2_link"/>)",
                R"(<parent link="wrist_2_link"/><child link="wrist_2_link"/>)") ==
        ":46: error: joint 'wrist_2_joint': link 'wrist_2_link' is its own ancestor (a URDF's joints form a tree)");
  const std::string found = EZS_BAD_INPUTS "/fuzz/urdf_joint_child_of_itself.urdf";
  CHECK(load_error(found) ==
        found +
            ":55: error: joint 'wrist_2_joint': link 'wrist_2_link' is its own ancestor (a URDF's joints form a "
            "tree)");
  // Two links each the other's parent, away from the root: urdfdom reads them.
  const EditedArm loop("loop", [](std::string& urdf) {
    replace(urdf, "</robot>",
            "<link name=\"a\"/><link name=\"b\"/>\n<joint name=\"ab\" type=\"fixed\"><parent link=\"a\"/>"
            "<child link=\"b\"/></joint>\n<joint name=\"ba\" type=\"fixed\"><parent link=\"b\"/><child "
            "link=\"a\"/></joint>\n</robot>");
  });
  // A link the child of two joints: refused before urdfdom builds anything.
  const EditedArm two_parents("two_parents", [](std::string& urdf) {
    replace(urdf, "</robot>",
            "<joint name=\"extra\" type=\"fixed\"><parent link=\"base_link\"/><child link=\"wrist_3_link\"/>"
            "</joint>\n</robot>");
  });
  CHECK(load_error(two_parents.path) == two_parents.path +
                                            ":95: error: link 'wrist_3_link' is the child of joints 'wrist_3_joint' "
                                            "and 'extra' (a link has one parent joint)");
  // The links are walked in name order: from a, whose parent b has a as its parent through ba.
  CHECK(load_error(loop.path) ==
        loop.path + ":97: error: joint 'ba': link 'a' is its own ancestor (a URDF's joints form a tree)");
}

TEST_CASE("a link a joint moves, without mass or shapes (between two joints), gets a body: the joint is simulated") {
  // The simulation made bodies only for links with mass or shapes, so this joint had no ODE joint, and reading
  // its angle made ODE abort (fuzz_urdf: tests/bad_inputs/fuzz/urdf_moving_link_without_body.urdf).
  // From `start` (all joints at 0 where it is empty), wrist 1 turned by 0.2 rad.
  const auto drive = [](const std::string& path, ezs::planner::Joints start) {
    const ArmModel arm = ArmModel::from_urdf(path);
    if (start.size() == 0) start = arm.zero();
    auto there = start;
    there[3] += 0.2;
    ezs::sim::SimWorld world(arm, {}, start);
    world.follow(ezs::planner::Trajectory({start, there}, arm.limits()));
    world.run_until_idle(5.0);
    return world.joints();
  };
  const EditedArm bare("bare_wrist", [](std::string& urdf) {
    replace(
        urdf,
        R"(<inertial><mass value="1.219"/><inertia ixx="0.0026" iyy="0.0026" izz="0.0022" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.035" length="0.05"/></geometry></collision>)",
        "");
  });
  const auto q = drive(bare.path, ezs_test::home());
  CHECK(std::abs(q[3] - (ezs_test::home()[3] + 0.2)) < 0.01);
  CHECK(drive(EZS_BAD_INPUTS "/fuzz/urdf_moving_link_without_body.urdf", {}).size() == 7);
}

TEST_CASE("a robot description of more than 500 collision shapes is refused at its root element") {
  // The demo arm has 10; its base's cylinder becomes `boxes` boxes.
  const auto with_boxes = [](int boxes) {
    return [boxes](std::string& urdf) {
      std::string collisions;
      for (int i = 0; i < boxes; ++i)
        collisions += R"(<collision><geometry><box size="0.01 0.01 0.01"/></geometry></collision>)";
      replace(
          urdf,
          R"(<collision><origin xyz="0 0 0.04"/><geometry><cylinder radius="0.075" length="0.08"/></geometry></collision>)",
          collisions);
    };
  };
  check_limit("shapes", with_boxes(491), with_boxes(492),
              ":5: error: a robot description of 501 collision shapes; the limit is 500 (docs/hardening.md, "
              "\"Limits\")");
}
