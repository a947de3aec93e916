// The simulated workcell: the arm from URDF as ODE bodies joined by hinges whose velocity motors follow a
// trajectory, a parallel gripper on slider motors, static scene shapes, dynamic objects; gravity, contacts
// and friction. Headless, fixed time step, deterministic (dWorldStep, a simple space, no randomness).
//
// Grasping: when the gripper closes and both fingers touch an object, the object is attached to the gripper
// by a fixed joint (released when it opens). ODE's friction pyramid holds a cup between two box fingers only
// with a contact stiffness, step size and friction tuned per object; attaching on two-finger contact is
// stable and deterministic, and the fingers still close on the object physically.
#pragma once

#include <ode/ode.h>

#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ezskiros/planner/trajectory.hpp"
#include "ezskiros/sim/ode_geometry.hpp"
#include "ezskiros/sim/scene_spec.hpp"

namespace ezs::sim {

struct SimOptions {
  double dt = 0.002;            // s
  double gravity = -9.81;       // m/s^2 along z
  double friction = 1.0;        // Coulomb mu
  double position_gain = 20.0;  // 1/s: the motors' correction of position error
  double floor_height = -0.75;  // m: a floor plane below the tables
};

class SimWorld {
 public:
  SimWorld(const planner::ArmModel& arm, const SceneSpec& scene, const planner::Joints& q0, SimOptions options = {});
  ~SimWorld();
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  void step();
  /// Steps until the trajectory and the gripper are done (or `max_seconds` of simulated time).
  void run_until_idle(double max_seconds = 30.0);
  void run_for(double seconds);
  [[nodiscard]] double time() const { return time_; }

  /// Follow `t` from now; the arm holds its last point afterwards.
  void follow(const planner::Trajectory& t);
  [[nodiscard]] bool moving() const;
  /// Finger opening target: the arm's finger_travel() open, 0 closed (it stops on an object).
  void set_gripper(double opening);
  [[nodiscard]] double gripper_opening() const;
  /// The gripper was last told to close (it holds, or tries to).
  [[nodiscard]] bool closing() const { return close_requested_; }

  [[nodiscard]] planner::Joints joints() const;
  [[nodiscard]] Eigen::Isometry3d tcp_pose() const;
  /// The simulated pose of link `link` (an index into the arm's links), or nothing for a link without a body
  /// (a frame such as the tcp). What the viewer draws: the physics, not the planner's forward kinematics.
  [[nodiscard]] std::optional<Eigen::Isometry3d> link_pose(std::size_t link) const;
  /// The pose of scene object `id` (static ones never move).
  [[nodiscard]] Eigen::Isometry3d object_pose(const std::string& id) const;
  /// The object attached to the gripper, if any.
  [[nodiscard]] std::optional<std::string> held() const;
  /// Detaches the held object and pushes it (a disturbance: knocks the cup out of the gripper). The gripper
  /// stays closed and does not grasp again until it is opened.
  void knock_out(const Eigen::Vector3d& impulse);
  [[nodiscard]] std::vector<std::string> object_ids() const;

 private:
  const planner::ArmModel& arm_;
  SimOptions options_;
  dWorldID world_ = nullptr;
  MeshData meshes_;  // destroyed after the space (its destructor runs first), as ODE needs
  dSpaceID space_ = nullptr;
  dJointGroupID contacts_ = nullptr;
  std::vector<dBodyID> link_body_;    // per link (nullptr: no body, e.g. the tcp frame)
  std::vector<dJointID> arm_joints_;  // per arm joint: a hinge, or a slider for a linear axis
  std::vector<double> joint_offset_;  // q at creation (ODE measures from there)
  // ODE's hinge angle is wrapped to (-pi, pi] about the creation pose: a joint more than pi from where it started
  // read 2 pi off, and its motor drove it the wrong way. The whole turns it has made, counted every step.
  std::vector<double> hinge_last_;  // the angle ODE gave at the last step
  std::vector<int> hinge_turns_;
  void count_turns();
  std::vector<dJointID> finger_joints_;  // slider per finger
  std::vector<dBodyID> object_body_;     // per scene object (nullptr: static)
  std::vector<dGeomID> object_geom_;
  std::vector<std::string> object_id_;
  std::deque<GeomOwner> owners_;
  GeomOwner floor_owner_;
  planner::Trajectory trajectory_;
  double trajectory_start_ = 0;
  double finger_target_ = arm_.finger_travel();
  bool close_requested_ = false;
  bool grip_lost_ = false;  // the gripper was told to close (its target then stops where it holds)
  double time_ = 0;
  dJointID grasp_ = nullptr;
  int grasped_ = -1;
  std::map<int, int> finger_touches_;  // object -> bitmask of fingers touching it this step
  planner::Joints hold_q_;

  void drive();
  void collide();
  void update_grasp();
};

}  // namespace ezs::sim
