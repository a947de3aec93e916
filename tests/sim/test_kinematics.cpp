#include <doctest/doctest.h>

#include <cmath>

#include "ezskiros/planner/arm_model.hpp"
#include "workcell.hpp"

using ezs::planner::ArmModel;
using ezs::planner::Joints;

TEST_CASE("the URDF arm: six revolute joints with limits, two fingers, shapes") {
  const ArmModel arm = ArmModel::from_urdf(EZS_ARM_URDF);
  REQUIRE(arm.limits().size() == 6);
  CHECK(arm.limits()[0].name == "shoulder_pan_joint");
  CHECK(arm.limits()[0].velocity == doctest::Approx(3.15));
  CHECK(arm.limits()[0].acceleration == ArmModel::kDefaultAcceleration);
  CHECK(arm.finger_limits().size() == 2);
  CHECK(arm.links()[static_cast<std::size_t>(arm.tip_link())].name == "tcp");
}

TEST_CASE("forward kinematics against hand-computed poses") {
  const ArmModel arm = ArmModel::from_urdf(EZS_ARM_URDF);
  // q = 0: shoulder (0, 0, 0.089159); the upper arm and forearm lie along +x (0.425 + 0.39225); the link offsets
  // 0.13585 - 0.1197 + 0.093 + 0.0823 along +y; wrist 3 hangs 0.09465 down; tool z points along +y, tcp 0.08 on.
  const auto frames = arm.link_frames(arm.zero());
  const auto tool0 =
      std::find_if(arm.links().begin(), arm.links().end(), [](const auto& l) { return l.name == "tool0"; });
  const Eigen::Vector3d p_tool0 = frames[static_cast<std::size_t>(tool0 - arm.links().begin())].translation();
  CHECK(p_tool0.x() == doctest::Approx(0.81725).epsilon(1e-9));
  CHECK(p_tool0.y() == doctest::Approx(0.19145).epsilon(1e-9));
  CHECK(p_tool0.z() == doctest::Approx(0.089159 - 0.09465).epsilon(1e-9));
  const Eigen::Isometry3d tcp = arm.fk(arm.zero());
  CHECK(tcp.translation().y() == doctest::Approx(0.19145 + 0.08).epsilon(1e-9));
  CHECK((tcp.linear() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitY()).norm() < 1e-9);
  // The base joint at +90 degrees turns everything about z: (x, y) -> (-y, x).
  Joints q = arm.zero();
  q[0] = M_PI / 2;
  const Eigen::Vector3d turned = arm.fk(q).translation();
  CHECK(turned.x() == doctest::Approx(-(0.19145 + 0.08)).epsilon(1e-9));
  CHECK(turned.y() == doctest::Approx(0.81725).epsilon(1e-9));
  // The shoulder lift at -90 degrees raises the straight arm: upper arm and forearm point up (+z) and the
  // wrist's 0.09465 drop turns into +x.
  q = arm.zero();
  q[1] = -M_PI / 2;
  const Eigen::Vector3d up = arm.fk(q).translation();
  CHECK(up.z() == doctest::Approx(0.089159 + 0.425 + 0.39225).epsilon(1e-9));
  CHECK(up.x() == doctest::Approx(0.09465).epsilon(1e-9));
}

TEST_CASE("the Jacobian matches finite differences of forward kinematics") {
  const ArmModel arm = ArmModel::from_urdf(EZS_ARM_URDF);
  const Joints q = ezs_test::home();
  const auto j = arm.jacobian(q);
  for (int i = 0; i < 6; ++i) {
    Joints dq = q;
    dq[i] += 1e-7;
    const Eigen::Vector3d v = (arm.fk(dq).translation() - arm.fk(q).translation()) / 1e-7;
    CHECK((v - j.block<3, 1>(0, i)).norm() < 1e-5);
  }
}

TEST_CASE("inverse kinematics round trips at 100 random reachable poses, within the joint limits") {
  const ArmModel arm = ArmModel::from_urdf(EZS_ARM_URDF);
  std::mt19937_64 rng(42);
  int solved = 0;
  for (int n = 0; n < 100; ++n) {
    Joints q(arm.dof());
    for (int i = 0; i < arm.dof(); ++i)
      q[i] = std::uniform_real_distribution<double>(arm.limits()[static_cast<std::size_t>(i)].lower,
                                                    arm.limits()[static_cast<std::size_t>(i)].upper)(rng);
    const Eigen::Isometry3d target = arm.fk(q);
    const auto r = arm.ik(target, ezs_test::home(), rng, 40);
    CAPTURE(n);
    REQUIRE(r.q.has_value());
    CHECK(arm.within_limits(*r.q));
    const Eigen::Isometry3d got = arm.fk(*r.q);
    CHECK((got.translation() - target.translation()).norm() < 1e-4);
    CHECK(Eigen::AngleAxisd(got.linear() * target.linear().transpose()).angle() < 1e-3);
    solved += r.q ? 1 : 0;
  }
  CHECK(solved == 100);
}

TEST_CASE("inverse kinematics says why when the target is out of reach, at once") {
  const ArmModel arm = ArmModel::from_urdf(EZS_ARM_URDF);
  std::mt19937_64 rng(1);
  const auto r = arm.ik(ezs_test::down_at(3.0, 0, 0.5), ezs_test::home(), rng);
  CHECK_FALSE(r.q.has_value());
  CHECK(r.reason == "the target is out of reach (3.04138 m from the base, reach 1.53913 m)");
  CHECK(r.attempts == 0);
}
