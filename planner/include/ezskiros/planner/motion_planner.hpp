// Planning in joint space with OMPL (RRTConnect by default), validity from a CollisionChecker, a
// deterministic shortcut simplifier, and time parameterisation. Deterministic for a seed: OMPL's sampler is
// seeded locally and planning stops after a bounded number of iterations as well as a time budget.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ezskiros/planner/arm_model.hpp"
#include "ezskiros/planner/collision_checker.hpp"
#include "ezskiros/planner/trajectory.hpp"

namespace ezs::planner {

struct PlanOptions {
  std::string planner = "RRTConnect";  // or RRT, RRTstar, PRM, KPIECE1, BiTRRT
  double time_budget = 2.0;            // seconds of wall time
  unsigned max_iterations = 20000;     // also a bound, so that the result does not depend on the machine's speed
  double resolution = 0.01;            // rad: the largest joint step between collision checks along a motion
  std::uint64_t seed = 1;
};

struct PlanResult {
  bool ok = false;
  std::vector<Joints> path;  // start ... goal, simplified
  Trajectory trajectory;
  std::string reason;          // why not ok: start or goal in collision (and what touches), out of limits, no path
  bool straight_line = false;  // the straight joint-space segment was free: OMPL was not needed
  double planning_seconds = 0;
};

class MotionPlanner {
 public:
  MotionPlanner(const ArmModel& arm, const CollisionChecker& checker) : arm_(arm), checker_(checker) {}

  [[nodiscard]] PlanResult plan(const Joints& start, const Joints& goal, const PlanOptions& options) const;
  /// Plans to a tool centre point pose: inverse kinematics (seeded from `start`, then random seeds from
  /// options.seed) to a collision-free configuration, then plan(); when no path reaches that configuration, up
  /// to kGoalConfigurations different ones are tried (each with the whole budget), as one goal configuration
  /// may lie where the start cannot go (the arm on the other side of itself).
  [[nodiscard]] PlanResult plan_to_pose(const Joints& start, const Eigen::Isometry3d& target,
                                        const PlanOptions& options) const;
  /// Every configuration along the straight joint-space segment, `resolution` apart, is collision-free.
  [[nodiscard]] bool motion_valid(const Joints& a, const Joints& b, double resolution) const;
  static constexpr int kGoalConfigurations = 3;

 private:
  const ArmModel& arm_;
  const CollisionChecker& checker_;
};

}  // namespace ezs::planner
