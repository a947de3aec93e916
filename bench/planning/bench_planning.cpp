// Planning and simulation figures, one row per arm and scene: the demo arm (primitive shapes), the 7-joint test
// arm, and the real UR5 of ../shared/robots with its collision meshes as triangle meshes and as convex hulls
// (with ezskiros's parallel gripper mounted), in the test workcell (a wall between two spots) and in a shelf of
// four boards. Each seed is one query, from the scene's start pose to a goal pose drawn from the seed: inverse
// kinematics and planning (RRTConnect), timed together, as a skill's motion is. Per row: success rate, median
// and p90 time of all queries, how many successes took the straight joint-space segment (OMPL not needed), and
// simulated seconds per wall second while the simulation executes the row's first plan. Prints a Markdown table,
// then why each failed query failed. Usage: bench_planning [seeds=50] [robots-dir=../shared/robots]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "../../tests/sim/workcell.hpp"
#include "ezskiros/planner/motion_planner.hpp"
#include "ezskiros/sim/ode_collision_checker.hpp"
#include "ezskiros/sim/sim_world.hpp"

namespace {
using namespace ezs;

struct Arm {
  std::string name;
  planner::ArmModel model;
};

struct Scene {
  std::string name;
  sim::SceneSpec spec;
  Eigen::Isometry3d start;
  std::function<Eigen::Isometry3d(std::mt19937_64&)> goal;
};

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

/// The tool pointing along +x (into a shelf), its fingers opening along y.
Eigen::Isometry3d forward_at(double x, double y, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  t.translation() = Eigen::Vector3d(x, y, z);
  return t;
}

Scene workcell() {
  // Goals above the table on either side of the wall (|y| > 0.1), tool down.
  return {"workcell", ezs_test::workcell(false), ezs_test::down_at(0.45, 0.3, 0.25), [](std::mt19937_64& rng) {
            const double side = uniform(rng, 0, 1) < 0.5 ? -1 : 1;
            return ezs_test::down_at(uniform(rng, 0.3, 0.55), side * uniform(rng, 0.12, 0.35), uniform(rng, 0.12, 0.3));
          }};
}

Scene shelf() {
  // Four 2 cm boards 20 cm apart (0.3 m deep, 0.8 m wide, from x = 0.45), two sides and a back; the start is in
  // the lowest slot, the goals in the three slots, tool forward.
  sim::SceneSpec s;
  s.objects.push_back({"floor", ezs_test::box(1.2, 1.2, 0.05, {0.4, 0, -0.025}), 0, ""});
  for (int b = 0; b < 4; ++b)
    s.objects.push_back({"board" + std::to_string(b), ezs_test::box(0.3, 0.8, 0.02, {0.6, 0, 0.01 + 0.2 * b}), 0, ""});
  for (const double y : {-0.41, 0.41})
    s.objects.push_back({"side", ezs_test::box(0.3, 0.02, 0.64, {0.6, y, 0.32}), 0, ""});
  s.objects.push_back({"back", ezs_test::box(0.02, 0.84, 0.64, {0.76, 0, 0.32}), 0, ""});
  return {"shelf", s, forward_at(0.52, -0.2, 0.11), [](std::mt19937_64& rng) {
            const int slot = std::uniform_int_distribution<int>(0, 2)(rng);
            return forward_at(uniform(rng, 0.48, 0.58), uniform(rng, -0.25, 0.25), 0.11 + 0.2 * slot);
          }};
}

/// A collision-free configuration at `pose`, from random seeds.
std::optional<planner::Joints> configuration_at(const planner::ArmModel& arm, const sim::OdeCollisionChecker& checker,
                                                const Eigen::Isometry3d& pose) {
  std::mt19937_64 rng(7);
  planner::Joints seed = arm.zero();
  if (arm.dof() == 6) seed = ezs_test::home();
  for (int attempt = 0; attempt < 50; ++attempt) {
    const auto ik = arm.ik(pose, seed, rng, 40);
    if (ik.q && !checker.in_collision(*ik.q)) return ik.q;
    for (int i = 0; i < arm.dof(); ++i)
      seed[i] = uniform(rng, arm.limits()[static_cast<std::size_t>(i)].lower,
                        arm.limits()[static_cast<std::size_t>(i)].upper);
  }
  return std::nullopt;
}

/// One row of the table; why queries failed is added to `failures`. Returns false when no query succeeded.
bool row(const Arm& arm, const Scene& scene, int seeds, std::vector<std::string>& failures) {
  const sim::OdeCollisionChecker checker(arm.model, scene.spec);
  const planner::MotionPlanner mp(arm.model, checker);
  const auto start = configuration_at(arm.model, checker, scene.start);
  if (!start) {
    std::printf("| %s | %s | the start pose has no collision-free configuration | | | | |\n", arm.name.c_str(),
                scene.name.c_str());
    return false;
  }
  std::vector<double> ms;
  int ok = 0, straight = 0;
  std::optional<planner::PlanResult> first;
  for (int s = 1; s <= seeds; ++s) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(s));
    const Eigen::Isometry3d goal = scene.goal(rng);
    planner::PlanOptions o;
    o.seed = static_cast<std::uint64_t>(s);
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = mp.plan_to_pose(*start, goal, o);
    ms.push_back(1000 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (!r.ok) {
      failures.push_back(arm.name + ", " + scene.name + ", seed " + std::to_string(s) + ": " + r.reason);
      continue;
    }
    ++ok;
    straight += r.straight_line;
    if (!first) first = r;
  }
  std::sort(ms.begin(), ms.end());
  const auto pct = [&](double p) {
    return ms[std::min(ms.size() - 1, static_cast<std::size_t>(p * static_cast<double>(ms.size())))];
  };
  double speed = 0;
  if (first) {
    sim::SimWorld world(arm.model, scene.spec, *start);
    world.follow(first->trajectory);
    const auto t0 = std::chrono::steady_clock::now();
    world.run_until_idle(first->trajectory.duration() + 2.0);
    speed = world.time() / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  std::printf("| %s | %s | %d/%d (%.0f%%) | %.1f | %.1f | %d/%d | %.1f |\n", arm.name.c_str(), scene.name.c_str(), ok,
              seeds, 100.0 * ok / seeds, pct(0.5), pct(0.9), straight, ok, speed);
  return ok > 0;
}
}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 50;
  const std::string robots = argc > 2 ? argv[2] : EZS_ROBOTS_DIR;
  std::vector<Arm> arms;
  arms.push_back({"demo arm (primitives)", planner::ArmModel::from_urdf(EZS_ARM_URDF)});
  arms.push_back({"7-joint arm (primitives)", planner::ArmModel::from_urdf(EZS_ARM7_URDF)});
  const std::string ur5 = robots + "/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf";
  if (std::filesystem::exists(ur5)) {
    planner::ArmModel meshes = planner::ArmModel::from_urdf(ur5, "tool0", {robots});
    meshes.mount_parallel_gripper();
    planner::ArmModel hulls = meshes;
    hulls.use_convex_hulls();
    arms.push_back({"UR5 (triangle meshes)", std::move(meshes)});
    arms.push_back({"UR5 (convex hulls)", std::move(hulls)});
  } else {
    std::printf("(%s is absent: the UR5 rows are skipped)\n\n", ur5.c_str());
  }
  std::printf(
      "%d queries per row; times in ms, inverse kinematics and RRTConnect together; straight line: the\n"
      "successes that took the straight joint-space segment; sim s/s: simulated seconds per wall second\n"
      "(dt %.3f s) executing the row's first plan.\n\n",
      seeds, sim::SimOptions{}.dt);
  std::printf("| arm | scene | success | median | p90 | straight line | sim s/s |\n|---|---|---|---|---|---|---|\n");
  bool all = true;
  std::vector<std::string> failures;
  for (const Scene& scene : {workcell(), shelf()})
    for (const Arm& arm : arms) all = row(arm, scene, seeds, failures) && all;
  std::printf("\nFailed queries:%s\n", failures.empty() ? " none" : "");
  for (const auto& f : failures) std::printf("- %s\n", f.c_str());
  return all ? 0 : 1;
}
