// Planning and simulation figures: success rate and median/p90 planning time over N seeds on the obstacle
// scene (above spot A to above spot B, around the wall), and simulated seconds per wall second while the arm
// executes the plan. Usage: bench_planning [seeds=50]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "../../tests/sim/workcell.hpp"
#include "ezskiros/planner/motion_planner.hpp"
#include "ezskiros/sim/ode_collision_checker.hpp"
#include "ezskiros/sim/sim_world.hpp"

int main(int argc, char** argv) {
  using namespace ezs;
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 50;
  const auto arm = planner::ArmModel::from_urdf(EZS_ARM_URDF);
  const auto scene = ezs_test::workcell();
  sim::OdeCollisionChecker checker(arm, scene);
  planner::MotionPlanner mp(arm, checker);
  std::mt19937_64 rng(7);
  const auto a = *arm.ik(ezs_test::down_at(0.45, 0.3, 0.25), ezs_test::home(), rng, 40).q;
  const auto b = *arm.ik(ezs_test::down_at(0.45, -0.3, 0.25), ezs_test::home(), rng, 40).q;
  std::vector<double> times;
  int ok = 0;
  planner::PlanResult sample;
  for (int s = 1; s <= seeds; ++s) {
    planner::PlanOptions o;
    o.seed = static_cast<std::uint64_t>(s);
    const auto r = mp.plan(a, b, o);
    times.push_back(r.planning_seconds);
    if (r.ok) {
      ++ok;
      if (sample.path.empty()) sample = r;
    }
  }
  std::sort(times.begin(), times.end());
  const auto pct = [&](double p) {
    return times[std::min(times.size() - 1, static_cast<std::size_t>(p * static_cast<double>(times.size())))];
  };
  std::printf("planning (RRTConnect, obstacle scene, %d seeds): success %d/%d (%.0f%%), median %.1f ms, p90 %.1f ms\n",
              seeds, ok, seeds, 100.0 * ok / seeds, 1000 * pct(0.5), 1000 * pct(0.9));
  sim::SimWorld world(arm, scene, a);
  world.follow(sample.trajectory);
  const auto t0 = std::chrono::steady_clock::now();
  world.run_until_idle(60);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("simulation: %.2f s simulated in %.3f s wall: %.1f simulated seconds per wall second (dt %.3f s)\n",
              world.time(), wall, world.time() / wall, sim::SimOptions{}.dt);
  return ok == seeds ? 0 : 1;
}
