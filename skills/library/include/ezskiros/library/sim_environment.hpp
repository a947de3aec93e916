// The simulated workcell as the executor's environment: the scene's shapes from the world model, the arm from
// URDF, ODE stepping per tick, the planner for move_arm, and perception of what the skills did not cause (an
// object knocked out of a closed gripper) written back into the world model.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ezskiros/planner/motion_planner.hpp"
#include "ezskiros/runtime/executor.hpp"
#include "ezskiros/runtime/frames.hpp"
#include "ezskiros/sim/ode_collision_checker.hpp"
#include "ezskiros/sim/sim_world.hpp"

namespace ezs::library {

/// Shapes of the scene elements that have one (skiros:Shape, SizeX/Y/Z, PositionX/Y/Z; Weight gives a mass to
/// manipulatable objects; the rest is static).
sim::SceneSpec scene_from_world(const runtime::WorldModel& world);

/// The pose of an element in the world: its PositionX/Y/Z and OrientationX/Y/Z/W in the frame its
/// skiros:BaseFrameId names, through the frame tree (runtime/frames.hpp); where the element gives no orientation,
/// the tool pointing down (the convention of the library's target poses).
Eigen::Isometry3d element_pose(const runtime::WorldModel& world, const std::string& id);
Eigen::Isometry3d element_pose(const runtime::WorldModel& world, const runtime::FrameIndex& frames,
                               const std::string& id);
/// The element's frame in the world: its pose composed up the frame tree; no orientation is the identity.
Eigen::Isometry3d element_frame(const runtime::WorldModel& world, const runtime::FrameIndex& frames,
                                const std::string& id);

/// Where the arm `arm_id` starts: where the world model says it is (its skiros:at pose), solved for by inverse
/// kinematics from a home configuration, else that home configuration. `run`'s launch check judges it
/// (check_start) and the simulation starts there.
planner::Joints start_configuration(const planner::ArmModel& arm, const runtime::WorldModel& world,
                                    const std::string& arm_id, std::uint64_t seed);

struct Disturbance {
  double at = 0;  // simulated seconds
  Eigen::Vector3d impulse = Eigen::Vector3d(0, 0.4, 0);
};

class SimEnvironment : public runtime::Environment {
 public:
  /// `shapes`: scene_from_world of the world, the shapes the launch checks judged; `start`: the arm's start
  /// configuration they judged (check_arm_and_scene's, start_configuration's).
  SimEnvironment(sim::SceneSpec shapes, const planner::Joints& start, std::uint64_t seed, planner::ArmModel arm);

  void advance() override;
  [[nodiscard]] double time() const override { return sim_->time(); }
  void perceive(runtime::WorldModel& world, runtime::ExecutionObserver& observer) override;

  [[nodiscard]] const planner::ArmModel& arm() const { return arm_; }
  sim::SimWorld& sim() { return *sim_; }
  /// Plans a move of the tcp to `target` from where the arm is, around what is where it is now.
  planner::PlanResult plan_to(const Eigen::Isometry3d& target);
  void schedule(Disturbance d) { disturbance_ = d; }
  /// After a failed run: lets loose objects come to rest and writes where they lie into the world model.
  void settle(runtime::WorldModel& world, runtime::ExecutionObserver& observer, double seconds = 2.0);
  [[nodiscard]] std::uint64_t seed() const { return seed_; }
  [[nodiscard]] const sim::SceneSpec& scene() const { return scene_; }
  [[nodiscard]] int plans() const { return plans_; }

  static constexpr double kTick = 0.02;  // seconds of simulation per executor tick

  /// Called after every tick and every plan (the recorder samples here).
  std::function<void(const sim::SimWorld&)> after_tick;
  std::function<void(double, const planner::PlanResult&)> after_plan;

 private:
  planner::ArmModel arm_;
  sim::SceneSpec scene_;
  std::unique_ptr<sim::SimWorld> sim_;
  std::unique_ptr<sim::OdeCollisionChecker> checker_;
  std::unique_ptr<planner::MotionPlanner> planner_;
  std::uint64_t seed_;
  int plans_ = 0;
  std::optional<Disturbance> disturbance_;
  [[nodiscard]] std::string support_of(const runtime::WorldModel& world, const std::string& object) const;
  void relocate(runtime::WorldModel& world, runtime::ExecutionObserver& observer, const std::string& object,
                const char* why);
  /// Writes where an object lies into the world model, in its base frame, and reports it.
  void record_pose(runtime::WorldModel& world, const runtime::FrameIndex& frames, runtime::ExecutionObserver& observer,
                   const std::string& object, const Eigen::Isometry3d& pose);
  std::optional<std::string> last_held_;
  std::map<std::string, Eigen::Vector3d> last_position_;  // each loose object's position at the previous tick
};

/// The primitives of the library, for the executor.
std::map<std::string, runtime::PrimitiveFactory> primitives();

}  // namespace ezs::library
