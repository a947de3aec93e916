#include "ezskiros/planner/goal_configurations.hpp"

namespace ezs::planner {

GoalConfigurations::GoalConfigurations(const ArmModel& arm, const CollisionChecker& checker,
                                       const Eigen::Isometry3d& target, const Joints& start, std::uint64_t seed)
    : arm_(arm), checker_(checker), target_(target), seed_(start), rng_(seed) {}

std::optional<Joints> GoalConfigurations::next() {
  while (tries_ < kTries && ik_failure_.empty()) {
    ++tries_;
    const IkResult ik = arm_.ik(target_, seed_, rng_, 20);
    if (!ik.q) {
      ik_failure_ = ik.reason;
      return std::nullopt;
    }
    const bool free = !checker_.in_collision(*ik.q);
    if (!free) last_contact_ = checker_.describe(*ik.q);
    // The next try starts from random joint values (drawn after every try, as the planner always has: a seed's
    // goals stay what they were).
    for (int i = 0; i < arm_.dof(); ++i)
      seed_[i] = std::uniform_real_distribution<double>(arm_.limits()[static_cast<std::size_t>(i)].lower,
                                                        arm_.limits()[static_cast<std::size_t>(i)].upper)(rng_);
    if (free) return ik.q;
  }
  return std::nullopt;
}

}  // namespace ezs::planner
