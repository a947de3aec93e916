#include "ezskiros/planner/motion_planner.hpp"

#include "ezskiros/planner/goal_configurations.hpp"

#include "number_text.hpp"

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include <chrono>
#include <random>

namespace ezs::planner {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

/// OMPL's samplers draw from a process-wide seed sequence; this one is seeded per plan, so that the same seed
/// gives the same samples whatever was planned before.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint64_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed));
  }
};

class SeededRRTConnect : public og::RRTConnect {
 public:
  SeededRRTConnect(const ob::SpaceInformationPtr& si, std::uint64_t seed) : og::RRTConnect(si) {
    rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed ^ 0x9e3779b97f4a7c15ull));
  }
};

Joints to_joints(const ob::State* s, int n) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  Joints q(n);
  for (int i = 0; i < n; ++i) q[i] = v->values[i];
  return q;
}

ob::PlannerPtr make_planner(const std::string& name, const ob::SpaceInformationPtr& si, std::uint64_t seed) {
  if (name == "RRTConnect") return std::make_shared<SeededRRTConnect>(si, seed);
  if (name == "RRT") return std::make_shared<og::RRT>(si);
  if (name == "RRTstar") return std::make_shared<og::RRTstar>(si);
  if (name == "PRM") return std::make_shared<og::PRM>(si);
  if (name == "KPIECE1") return std::make_shared<og::KPIECE1>(si);
  if (name == "BiTRRT") return std::make_shared<og::BiTRRT>(si);
  return nullptr;
}

/// Shortcutting with its own seeded generator (OMPL's simplifier draws from the process-wide sequence).
std::vector<Joints> shortcut(std::vector<Joints> path, const MotionPlanner& mp, double resolution, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  for (int attempt = 0; attempt < 200 && path.size() > 2; ++attempt) {
    std::uniform_int_distribution<std::size_t> pick(0, path.size() - 1);
    std::size_t i = pick(rng), j = pick(rng);
    if (i > j) std::swap(i, j);
    if (j < i + 2) continue;
    if (mp.motion_valid(path[i], path[j], resolution))
      path.erase(path.begin() + static_cast<long>(i) + 1, path.begin() + static_cast<long>(j));
  }
  return path;
}

}  // namespace

bool MotionPlanner::motion_valid(const Joints& a, const Joints& b, double resolution) const {
  const double longest = (b - a).cwiseAbs().maxCoeff();
  const int steps = std::max(1, static_cast<int>(std::ceil(longest / resolution)));
  for (int k = 0; k <= steps; ++k)
    if (checker_.in_collision(a + (b - a) * (static_cast<double>(k) / steps))) return false;
  return true;
}

PlanResult MotionPlanner::plan(const Joints& start, const Joints& goal, const PlanOptions& options) const {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult r;
  auto done = [&]() -> PlanResult {
    r.planning_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  };
  if (!arm_.within_limits(start)) return r.reason = "the start configuration is outside the joint limits", done();
  if (!arm_.within_limits(goal)) return r.reason = "the goal configuration is outside the joint limits", done();
  if (checker_.in_collision(start))
    return r.reason = "the start configuration is in collision: " + checker_.describe(start), done();
  if (checker_.in_collision(goal))
    return r.reason = "the goal configuration is in collision: " + checker_.describe(goal), done();
  if (motion_valid(start, goal, options.resolution)) {
    r.ok = true;
    r.straight_line = true;
    r.path = {start, goal};
    r.trajectory = Trajectory(r.path, arm_.limits());
    return done();
  }

  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  const int n = arm_.dof();
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(n));
  ob::RealVectorBounds bounds(static_cast<unsigned>(n));
  for (int i = 0; i < n; ++i) {
    bounds.setLow(i, arm_.limits()[static_cast<std::size_t>(i)].lower);
    bounds.setHigh(i, arm_.limits()[static_cast<std::size_t>(i)].upper);
  }
  space->setBounds(bounds);
  const std::uint64_t seed = options.seed;
  space->setStateSamplerAllocator([seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed); });
  og::SimpleSetup ss(space);
  ss.setStateValidityChecker([this, n](const ob::State* s) { return !checker_.in_collision(to_joints(s, n)); });
  // OMPL's resolution is a fraction of the space's extent: convert from radians.
  ss.getSpaceInformation()->setStateValidityCheckingResolution(options.resolution / space->getMaximumExtent());
  ob::ScopedState<> s(space), g(space);
  for (int i = 0; i < n; ++i) {
    s[static_cast<unsigned>(i)] = start[i];
    g[static_cast<unsigned>(i)] = goal[i];
  }
  ss.setStartAndGoalStates(s, g);
  ob::PlannerPtr planner = make_planner(options.planner, ss.getSpaceInformation(), seed);
  if (!planner) return r.reason = "unknown planner '" + options.planner + "'", done();
  ss.setPlanner(planner);
  unsigned iterations = 0;
  const unsigned max_iterations = options.max_iterations;
  const auto deadline = t0 + std::chrono::duration<double>(options.time_budget);
  const ob::PlannerTerminationCondition ptc(
      [&] { return ++iterations > max_iterations || std::chrono::steady_clock::now() > deadline; });
  const ob::PlannerStatus status = ss.solve(ptc);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    r.reason = "no collision-free path found within " + number_text(options.time_budget) + " s / " +
               std::to_string(max_iterations) + " iterations (" + options.planner + ")";
    return done();
  }
  std::vector<Joints> path;
  for (const ob::State* st : ss.getSolutionPath().getStates()) path.push_back(to_joints(st, n));
  r.path = shortcut(std::move(path), *this, options.resolution, seed);
  r.ok = true;
  r.trajectory = Trajectory(r.path, arm_.limits());
  return done();
}

PlanResult MotionPlanner::plan_to_pose(const Joints& start, const Eigen::Isometry3d& target,
                                       const PlanOptions& options) const {
  GoalConfigurations goals(arm_, checker_, target, start, options.seed);
  int planned = 0;
  PlanResult failed;
  while (const std::optional<Joints> goal = goals.next()) {
    // A goal configuration the start cannot reach (another component of the free space): try another.
    PlanResult r = plan(start, *goal, options);
    if (r.ok) return r;
    failed = std::move(r);
    if (++planned == kGoalConfigurations) break;
  }
  if (planned > 1) failed.reason += " (to each of " + std::to_string(planned) + " goal configurations)";
  if (planned > 0) return failed;
  PlanResult r;
  r.reason = !goals.ik_failure().empty()
                 ? "inverse kinematics: " + goals.ik_failure()
                 : "every inverse-kinematics solution for the target is in collision (" + goals.last_contact() + ")";
  return r;
}

}  // namespace ezs::planner
