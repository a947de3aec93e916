// Arms other than 6 revolute joints: a redundant 7-joint arm (tests/sim/data/ezs_arm7.urdf, the demo arm with a
// roll joint in the upper arm), the demo arm on a linear axis, and chains ezskiros does not plan for.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

#include "edited_arm.hpp"
#include "ezskiros/planner/arm_model.hpp"
#include "ezskiros/planner/motion_planner.hpp"
#include "ezskiros/sim/ode_collision_checker.hpp"
#include "ezskiros/sim/sim_world.hpp"
#include "workcell.hpp"

using ezs::planner::ArmModel;
using ezs::planner::Joints;
using ezs_test::EditedArm;
using ezs_test::load_error;
using ezs_test::replace;

namespace {
const std::string kArm7 = EZS_ARM7_URDF;

/// The 7-joint arm's configuration that puts every link where the demo arm's q puts it (the roll joint at 0).
Joints with_roll(const Joints& q6, double roll) {
  Joints q(7);
  q << q6[0], q6[1], roll, q6[2], q6[3], q6[4], q6[5];
  return q;
}

/// How far q is from the middle of every joint's range: the redundant arm's null-space objective.
double off_middle(const ArmModel& arm, const Joints& q) {
  double sum = 0;
  for (int i = 0; i < arm.dof(); ++i) {
    const auto& l = arm.limits()[static_cast<std::size_t>(i)];
    const double d = (q[i] - (l.lower + l.upper) / 2) / (l.upper - l.lower);
    sum += d * d;
  }
  return sum;
}

/// The demo arm on a 1 m rail along x: a world link, and a prismatic joint to the arm's base.
void put_on_rail(std::string& urdf) {
  replace(urdf, "<link name=\"base_link\">",
          "<link name=\"rail\"/>\n<joint name=\"rail_joint\" type=\"prismatic\"><parent link=\"rail\"/>"
          "<child link=\"base_link\"/><axis xyz=\"1 0 0\"/>"
          "<limit lower=\"-0.5\" upper=\"0.5\" effort=\"500\" velocity=\"0.5\"/></joint>\n<link name=\"base_link\">");
}

}  // namespace

TEST_CASE("a 7-joint arm: seven joints planned, and with the roll joint at 0 its links are the demo arm's") {
  const ArmModel arm7 = ArmModel::from_urdf(kArm7);
  const ArmModel arm6 = ArmModel::from_urdf(EZS_ARM_URDF);
  REQUIRE(arm7.dof() == 7);
  CHECK(arm7.limits()[2].name == "upper_arm_roll_joint");
  CHECK(arm7.finger_limits().size() == 2);
  CHECK(arm7.warnings().empty());
  CHECK(arm7.links()[static_cast<std::size_t>(arm7.tip_link())].name == "tcp");
  const Joints q6 = ezs_test::home();
  CHECK((arm7.fk(with_roll(q6, 0)).matrix() - arm6.fk(q6).matrix()).norm() < 1e-12);
  // Rolling the upper arm moves the elbow and the tool: the joint is real.
  CHECK((arm7.fk(with_roll(q6, 0.5)).translation() - arm6.fk(q6).translation()).norm() > 0.05);
}

TEST_CASE("the 7-joint arm's Jacobian (6 x 7) matches finite differences of forward kinematics") {
  const ArmModel arm = ArmModel::from_urdf(kArm7);
  const Joints q = with_roll(ezs_test::home(), 0.4);
  const auto j = arm.jacobian(q);
  REQUIRE(j.cols() == 7);
  for (int i = 0; i < 7; ++i) {
    Joints dq = q;
    dq[i] += 1e-7;
    const Eigen::Vector3d v = (arm.fk(dq).translation() - arm.fk(q).translation()) / 1e-7;
    const Eigen::AngleAxisd w(arm.fk(dq).linear() * arm.fk(q).linear().transpose());
    CAPTURE(i);
    CHECK((v - j.block<3, 1>(0, i)).norm() < 1e-5);
    CHECK((w.axis() * w.angle() / 1e-7 - j.block<3, 1>(3, i)).norm() < 1e-5);
  }
}

TEST_CASE("7-joint inverse kinematics: 100 random reachable poses, within the limits") {
  const ArmModel arm = ArmModel::from_urdf(kArm7);
  std::mt19937_64 rng(7);
  for (int n = 0; n < 100; ++n) {
    Joints q(7);
    for (int i = 0; i < 7; ++i)
      q[i] = std::uniform_real_distribution<double>(arm.limits()[static_cast<std::size_t>(i)].lower,
                                                    arm.limits()[static_cast<std::size_t>(i)].upper)(rng);
    const Eigen::Isometry3d target = arm.fk(q);
    const auto r = arm.ik(target, with_roll(ezs_test::home(), 0), rng, 40);
    CAPTURE(n);
    REQUIRE(r.q.has_value());
    CHECK(arm.within_limits(*r.q));
    CHECK((arm.fk(*r.q).translation() - target.translation()).norm() < 1e-5);
  }
}

TEST_CASE("the null-space objective: from a solution near a joint limit, IK keeps the tip and moves to the middle") {
  const ArmModel arm = ArmModel::from_urdf(kArm7);
  const Joints near_limit = with_roll(ezs_test::home(), 2.4);  // the roll joint's limit is 2.6
  const Eigen::Isometry3d target = arm.fk(near_limit);
  std::mt19937_64 rng(1);
  const auto r = arm.ik(target, near_limit, rng);
  REQUIRE(r.q.has_value());
  CHECK(r.attempts == 1);
  CHECK((arm.fk(*r.q).translation() - target.translation()).norm() < 1e-5);
  const Eigen::AngleAxisd turned(arm.fk(*r.q).linear() * target.linear().transpose());
  CHECK(turned.angle() < 1e-4);
  CHECK(off_middle(arm, *r.q) < off_middle(arm, near_limit));
  CHECK((*r.q)[2] < 2.3);
  // A 6-joint arm has no null space: a seed on target is the solution, unchanged.
  const ArmModel arm6 = ArmModel::from_urdf(EZS_ARM_URDF);
  const auto r6 = arm6.ik(arm6.fk(ezs_test::home()), ezs_test::home(), rng);
  REQUIRE(r6.q.has_value());
  CHECK(*r6.q == ezs_test::home());
}

TEST_CASE("the 7-joint arm plans around the workcell and the simulation follows the plan to its end") {
  const ArmModel arm = ArmModel::from_urdf(kArm7);
  const ezs::sim::SceneSpec scene = ezs_test::workcell();
  const ezs::sim::OdeCollisionChecker checker(arm, scene);
  const ezs::planner::MotionPlanner planner(arm, checker);
  std::mt19937_64 rng(3);
  const auto above_cup = arm.ik(ezs_test::down_at(0.45, 0.3, 0.25), with_roll(ezs_test::home(), 0), rng, 40);
  REQUIRE(above_cup.q.has_value());
  const Joints start = *above_cup.q;
  const auto r = planner.plan_to_pose(start, ezs_test::down_at(0.45, -0.3, 0.25), {});
  REQUIRE_MESSAGE(r.ok, r.reason);
  REQUIRE(r.path.back().size() == 7);
  ezs::sim::SimWorld world(arm, scene, start);
  world.follow(r.trajectory);
  world.run_until_idle(r.trajectory.duration() + 2.0);
  CHECK((world.tcp_pose().translation() - Eigen::Vector3d(0.45, -0.3, 0.25)).norm() < 0.01);
}

TEST_CASE("a prismatic joint along the chain is a linear axis: planned, in the Jacobian, driven in simulation") {
  const EditedArm rail("rail", put_on_rail);
  const ArmModel arm = ArmModel::from_urdf(rail.path);
  REQUIRE(arm.dof() == 7);
  CHECK(arm.limits()[0].name == "rail_joint");
  CHECK(arm.finger_limits().size() == 2);
  const ArmModel arm6 = ArmModel::from_urdf(EZS_ARM_URDF);
  Joints q(7);
  q << 0.3, 0.0, -1.2, 1.6, -1.97, -1.57, 0.0;
  CHECK((arm.fk(q).translation() - arm6.fk(ezs_test::home()).translation() - Eigen::Vector3d(0.3, 0, 0)).norm() <
        1e-12);
  const auto j = arm.jacobian(q);
  CHECK((j.col(0) - (Eigen::Matrix<double, 6, 1>() << 1, 0, 0, 0, 0, 0).finished()).norm() < 1e-12);
  // The simulation drives the slider like a hinge: 20 cm along the rail, the arm's joints held.
  Joints there = q;
  there[0] = 0.1;
  ezs::sim::SimWorld world(arm, {}, q);
  world.follow(ezs::planner::Trajectory({q, there}, arm.limits()));
  world.run_until_idle(5.0);
  CHECK(std::abs(world.joints()[0] - 0.1) < 0.005);
  CHECK((world.tcp_pose().translation() - arm.fk(there).translation()).norm() < 0.01);
}

TEST_CASE("chains ezskiros does not plan for are refused, naming the URDF, the tip's line and the count") {
  const EditedArm five("five_joints", [](std::string& urdf) {
    replace(urdf, "<joint name=\"wrist_3_joint\" type=\"revolute\">", "<joint name=\"wrist_3_joint\" type=\"fixed\">");
  });
  CHECK(load_error(five.path) ==
        five.path + ":94: error: the chain to 'tcp' has 5 revolute joints; ezskiros plans for 6 or 7");
  const EditedArm two_rails("two_rails", [](std::string& urdf) {
    put_on_rail(urdf);
    replace(urdf, "<link name=\"rail\"/>",
            "<link name=\"rail2\"/>\n<joint name=\"rail2_joint\" type=\"prismatic\"><parent link=\"rail2\"/>"
            "<child link=\"rail\"/><axis xyz=\"0 1 0\"/><limit lower=\"-0.5\" upper=\"0.5\" effort=\"500\" "
            "velocity=\"0.5\"/></joint>\n<link name=\"rail\"/>");
  });
  CHECK(load_error(two_rails.path) ==
        two_rails.path +
            ":98: error: the chain to 'tcp' has 2 prismatic joints; ezskiros plans for at most one (a linear axis)");
}

TEST_CASE("a turning joint off the chain to the tip named (a finger that rotates) is held fixed, with a warning") {
  const EditedArm turning("turning_finger", [](std::string& urdf) {
    replace(urdf, "<joint name=\"finger_left_joint\" type=\"prismatic\">",
            "<joint name=\"finger_left_joint\" type=\"revolute\">");
  });
  // Without --tip the longest chain would end at that finger (7 revolute joints): the user names the tip.
  const ArmModel guessed = ArmModel::from_urdf(turning.path);
  CHECK(guessed.links()[static_cast<std::size_t>(guessed.tip_link())].name == "finger_left");
  const ArmModel arm = ArmModel::from_urdf(turning.path, "tcp");
  CHECK(arm.dof() == 6);
  CHECK(arm.finger_limits().size() == 1);
  REQUIRE(arm.warnings().size() == 1);
  CHECK(arm.warnings()[0] == turning.path +
                                 ": joint 'finger_left_joint' off the chain to 'tcp' turns; it is held fixed "
                                 "(ezskiros drives sliding fingers)");
}
