#include "ezskiros/planner/trajectory.hpp"

#include <algorithm>
#include <cmath>

namespace ezs::planner {

Trajectory::Trajectory(const std::vector<Joints>& path, const std::vector<JointLimits>& limits) : path_(path) {
  double t = 0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Joints d = path[i + 1] - path[i];
    // In the segment's normalised coordinate s in [0, 1], joint j moves d_j * s: its limits become
    // ds/dt <= v_j/|d_j| and d2s/dt2 <= a_j/|d_j|. The tightest of them bounds the common profile.
    double v = 1e300, a = 1e300;
    for (int j = 0; j < d.size(); ++j) {
      const double dist = std::abs(d[j]);
      if (dist < 1e-12) continue;
      v = std::min(v, limits[static_cast<std::size_t>(j)].velocity / dist);
      a = std::min(a, limits[static_cast<std::size_t>(j)].acceleration / dist);
    }
    double ta = 0, duration = 0, peak = 0;
    if (v < 1e300) {
      if (1.0 >= v * v / a) {  // trapezoid: reaches the top rate
        ta = v / a;
        duration = 1.0 / v + v / a;
        peak = v;
      } else {  // triangle
        ta = std::sqrt(1.0 / a);
        duration = 2.0 * ta;
        peak = a * ta;
      }
    }
    starts_.push_back(t);
    durations_.push_back(duration);
    accel_time_.push_back(ta);
    peak_.push_back(peak);
    t += duration;
  }
}

TrajectoryPoint Trajectory::at(double t) const {
  if (path_.empty()) return {};
  const Joints rest = Joints::Zero(path_.front().size());
  if (starts_.empty() || t <= 0) return {path_.front(), rest};
  if (t >= duration()) return {path_.back(), rest};
  const auto it = std::upper_bound(starts_.begin(), starts_.end(), t);
  const std::size_t i = static_cast<std::size_t>(std::distance(starts_.begin(), it)) - 1;
  const double T = durations_[i], ta = accel_time_[i], p = peak_[i], u = t - starts_[i];
  double s = 0, sd = 0;
  if (T <= 0) {
    s = 1;
  } else if (u < ta) {
    sd = p * u / ta;
    s = 0.5 * p * u * u / ta;
  } else if (u <= T - ta) {
    sd = p;
    s = 0.5 * p * ta + p * (u - ta);
  } else {
    const double r = T - u;
    sd = p * r / ta;
    s = 1.0 - 0.5 * p * r * r / ta;
  }
  const Joints d = path_[i + 1] - path_[i];
  return {path_[i] + d * s, d * sd};
}

}  // namespace ezs::planner
