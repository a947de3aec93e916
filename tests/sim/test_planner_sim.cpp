// Planning around the obstacle, executing in ODE, grasping, failures with reasons, determinism.
#include <doctest/doctest.h>

#include <chrono>

#include "ezskiros/planner/motion_planner.hpp"
#include "ezskiros/sim/ode_collision_checker.hpp"
#include "ezskiros/sim/sim_world.hpp"
#include "workcell.hpp"

using namespace ezs;
using planner::Joints;

namespace {
struct Cell {
  planner::ArmModel arm = planner::ArmModel::from_urdf(EZS_ARM_URDF);
  sim::SceneSpec scene = ezs_test::workcell();
  sim::OdeCollisionChecker checker{arm, scene};
  planner::MotionPlanner mp{arm, checker};
  Joints ik(const Eigen::Isometry3d& t) const {
    std::mt19937_64 rng(7);
    const auto r = arm.ik(t, ezs_test::home(), rng, 40);
    REQUIRE(r.q.has_value());
    return *r.q;
  }
};
}  // namespace

TEST_CASE("the obstacle is in the way: a straight joint-space move collides, the plan goes around it") {
  Cell c;
  const Joints a = c.ik(ezs_test::down_at(0.45, 0.3, 0.25));
  const Joints b = c.ik(ezs_test::down_at(0.45, -0.3, 0.25));
  REQUIRE_FALSE(c.checker.in_collision(a));
  REQUIRE_FALSE(c.checker.in_collision(b));
  CHECK_FALSE(c.mp.motion_valid(a, b, 0.01));
  planner::PlanOptions o;
  o.seed = 3;
  const auto r = c.mp.plan(a, b, o);
  REQUIRE_MESSAGE(r.ok, r.reason);
  CHECK(r.path.size() >= 3);
  // Re-checked at five times the planner's resolution.
  for (std::size_t i = 0; i + 1 < r.path.size(); ++i) CHECK(c.mp.motion_valid(r.path[i], r.path[i + 1], 0.002));
  // The trajectory stays within the limits.
  for (double t = 0; t < r.trajectory.duration(); t += 0.01) {
    const auto p = r.trajectory.at(t);
    for (int j = 0; j < 6; ++j) CHECK(std::abs(p.qd[j]) <= c.arm.limits()[static_cast<std::size_t>(j)].velocity + 1e-9);
  }

  SUBCASE("executing the plan in ODE ends within tolerance of the goal") {
    sim::SimWorld world(c.arm, ezs_test::workcell(false), a);
    world.follow(r.trajectory);
    world.run_until_idle(r.trajectory.duration() + 5.0);
    CHECK((world.joints() - b).cwiseAbs().maxCoeff() < 0.01);
    CHECK((world.tcp_pose().translation() - Eigen::Vector3d(0.45, -0.3, 0.25)).norm() < 0.005);
  }
}

TEST_CASE("the same seed gives the same trajectory, bit for bit") {
  Cell c;
  const Joints a = c.ik(ezs_test::down_at(0.45, 0.3, 0.25));
  const Joints b = c.ik(ezs_test::down_at(0.45, -0.3, 0.25));
  planner::PlanOptions o;
  o.seed = 11;
  const auto r1 = c.mp.plan(a, b, o);
  const auto r2 = c.mp.plan(a, b, o);
  REQUIRE(r1.ok);
  REQUIRE(r2.ok);
  REQUIRE(r1.path.size() == r2.path.size());
  for (std::size_t i = 0; i < r1.path.size(); ++i) CHECK(r1.path[i] == r2.path[i]);
  Joints end1, end2;
  for (Joints* end : {&end1, &end2}) {
    sim::SimWorld world(c.arm, ezs_test::workcell(), a);
    world.follow(r1.trajectory);
    world.run_until_idle(r1.trajectory.duration() + 2.0);
    *end = world.joints();
  }
  CHECK(end1 == end2);  // exact equality: the simulation is deterministic too
}

TEST_CASE("a closed gripper lifts a cup 10 cm and holds it for 2 s of simulated time") {
  Cell c;
  const Joints grasp = c.ik(ezs_test::down_at(0.45, 0.3, 0.07));
  const Joints lifted = c.ik(ezs_test::down_at(0.45, 0.3, 0.17));
  sim::SimWorld world(c.arm, ezs_test::workcell(), grasp);
  world.run_for(0.5);  // the cup settles between the open fingers
  const double z0 = world.object_pose("cup").translation().z();
  world.set_gripper(0.0);
  world.run_until_idle(3.0);
  REQUIRE(world.held() == std::optional<std::string>("cup"));
  CHECK(world.gripper_opening() > 0.02);  // the fingers stopped on the cup (0.06 wide)
  world.follow(planner::Trajectory({grasp, lifted}, c.arm.limits()));
  world.run_until_idle(5.0);
  world.run_for(2.0);
  CHECK(world.held() == std::optional<std::string>("cup"));
  CHECK(world.object_pose("cup").translation().z() - z0 == doctest::Approx(0.10).epsilon(0.05));
  world.set_gripper(0.04);
  world.run_for(1.0);
  CHECK_FALSE(world.held().has_value());  // opened: released, the cup falls back
  CHECK(world.object_pose("cup").translation().z() < z0 + 0.02);
}

TEST_CASE("an unreachable goal and a goal in collision fail with a clear reason, in bounded time") {
  Cell c;
  const Joints start = c.ik(ezs_test::down_at(0.45, 0.3, 0.25));
  planner::PlanOptions o;
  o.time_budget = 1.0;
  const auto t0 = std::chrono::steady_clock::now();
  const auto far = c.mp.plan_to_pose(start, ezs_test::down_at(2.0, 0.0, 0.5), o);
  CHECK_FALSE(far.ok);
  CHECK(far.reason.rfind("inverse kinematics: the target is out of reach", 0) == 0);
  const auto inside = c.mp.plan_to_pose(start, ezs_test::down_at(0.45, 0.0, 0.2), o);
  CHECK_FALSE(inside.ok);
  CHECK(inside.reason.rfind("every inverse-kinematics solution for the target is in collision (", 0) == 0);
  CHECK(inside.reason.find("wall") != std::string::npos);
  Joints in_wall = c.ik(ezs_test::down_at(0.45, 0.0, 0.2));
  const auto blocked = c.mp.plan(start, in_wall, o);
  CHECK_FALSE(blocked.ok);
  CHECK(blocked.reason.rfind("the goal configuration is in collision: ", 0) == 0);
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(30));  // a bound, not a timing claim
}

namespace {
/// Free space cut in two by a slab across the base joint (0.5 < q0 < 0.7 is in collision, whatever the others).
struct SlabChecker : planner::CollisionChecker {
  [[nodiscard]] bool in_collision(const Joints& q) const override { return q[0] > 0.5 && q[0] < 0.7; }
  [[nodiscard]] std::string describe(const Joints& q) const override { return in_collision(q) ? "the slab" : ""; }
};
}  // namespace

TEST_CASE("planning to a pose tries another goal configuration when the first lies beyond the start's reach") {
  const planner::ArmModel arm = planner::ArmModel::from_urdf(EZS_ARM_URDF);
  const SlabChecker slab;
  const planner::MotionPlanner mp(arm, slab);
  const Joints start = ezs_test::home();  // q0 = 0: this side of the slab
  // A pose beside the base at an angle past the slab: its nearest solution turns the base to beyond 0.7, the
  // other (the shoulder on the far side, the base turned back by about pi) is on the start's side.
  Joints beyond = start;
  beyond[0] = 1.2;
  const Eigen::Isometry3d target = arm.fk(beyond);
  planner::PlanOptions o;
  o.max_iterations = 2000;
  const auto direct = mp.plan(start, beyond, o);
  REQUIRE_FALSE(direct.ok);
  CHECK(direct.reason == "no collision-free path found within 2 s / 2000 iterations (RRTConnect)");
  const auto r = mp.plan_to_pose(start, target, o);
  REQUIRE_MESSAGE(r.ok, r.reason);
  CHECK(r.path.back()[0] < 0.5);
  CHECK((arm.fk(r.path.back()).translation() - target.translation()).norm() < 1e-4);
}

TEST_CASE("a joint driven more than pi from where the simulation started it is read, and driven, where it is") {
  // ODE's hinge angle is wrapped to (-pi, pi] about the pose the joint was made in: the elbow started at 1.6 and
  // driven to -1.9 (3.5 rad) read 2 pi off past -1.54, and its motor turned it back the wrong way. A place under a
  // board (docs/launch-checks.md) whose approach turned the elbow so was planned clear, and the arm stopped against
  // the board 32 cm from the target.
  const planner::ArmModel arm = planner::ArmModel::from_urdf(EZS_ARM_URDF);
  Joints from(arm.dof()), to(arm.dof());
  from << 0.4, -1.4, 1.6, -1.8, -1.57, -1.2;
  to << 0.6, -2.3, -1.9, -0.8, 1.5, 0.0;
  sim::SimWorld world(arm, {}, from);
  const planner::Trajectory t({from, to}, arm.limits());
  world.follow(t);
  double worst = 0;  // the largest distance from the trajectory, over every joint and step
  while (world.time() < t.duration()) {
    world.step();
    worst = std::max(worst, (world.joints() - t.at(world.time()).q).cwiseAbs().maxCoeff());
  }
  world.run_for(0.5);
  CHECK(worst < 0.01);
  CHECK((world.joints() - to).cwiseAbs().maxCoeff() < 1e-3);
  CHECK((world.tcp_pose().translation() - arm.fk(to).translation()).norm() < 1e-3);
}
