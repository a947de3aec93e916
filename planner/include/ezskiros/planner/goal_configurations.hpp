// The goal configurations of a motion to a tool pose, in the order the planner tries them
// (MotionPlanner::plan_to_pose) and `run`'s launch check asks for the first (library::check_reach): so that what the
// launch judges of a pose is what the planner will meet there.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>

#include "ezskiros/planner/arm_model.hpp"
#include "ezskiros/planner/collision_checker.hpp"

namespace ezs::planner {

class GoalConfigurations {
 public:
  /// Inverse kinematics at most this many times: from `start`, then from random joint values.
  static constexpr int kTries = 8;

  /// The goals for the tool centre point at `target`, from `start`, random seeds drawn from `seed`. `checker`
  /// must outlive this.
  GoalConfigurations(const ArmModel& arm, const CollisionChecker& checker, const Eigen::Isometry3d& target,
                     const Joints& start, std::uint64_t seed);

  /// The next solution the checker finds free of collisions; nothing once the tries are spent, or as soon as one
  /// finds no solution at all (ik_failure() then says why).
  std::optional<Joints> next();
  /// Why the last try found no solution (ArmModel::ik's reason); empty if every try found one.
  [[nodiscard]] const std::string& ik_failure() const { return ik_failure_; }
  /// What the last solution in collision touched (CollisionChecker::describe); empty if none was.
  [[nodiscard]] const std::string& last_contact() const { return last_contact_; }

 private:
  const ArmModel& arm_;
  const CollisionChecker& checker_;
  Eigen::Isometry3d target_;
  Joints seed_;
  std::mt19937_64 rng_;
  int tries_ = 0;
  std::string ik_failure_, last_contact_;
};

}  // namespace ezs::planner
