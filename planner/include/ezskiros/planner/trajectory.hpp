// Time parameterisation: a joint-space path becomes a trajectory within the joint velocity and acceleration
// limits. Each segment is a synchronised trapezoidal profile from rest to rest (the limiting joint at its
// limits, the others scaled), so every joint stays within its limits by construction.
#pragma once

#include <vector>

#include "ezskiros/planner/arm_model.hpp"

namespace ezs::planner {

struct TrajectoryPoint {
  Joints q;
  Joints qd;
};

class Trajectory {
 public:
  Trajectory() = default;
  Trajectory(const std::vector<Joints>& path, const std::vector<JointLimits>& limits);

  [[nodiscard]] double duration() const { return starts_.empty() ? 0.0 : starts_.back() + durations_.back(); }
  [[nodiscard]] TrajectoryPoint at(double t) const;
  [[nodiscard]] const std::vector<Joints>& waypoints() const { return path_; }
  [[nodiscard]] bool empty() const { return path_.empty(); }

 private:
  std::vector<Joints> path_;
  std::vector<double> starts_, durations_, accel_time_, peak_;  // per segment: start, length, ramp time, peak of ds/dt
};

}  // namespace ezs::planner
