// The planner's CollisionChecker with ODE: the arm's collision shapes placed by forward kinematics and
// asked against the scene's shapes and against each other (non-adjacent links only).
#pragma once

#include <ode/ode.h>

#include <deque>
#include <optional>
#include <vector>

#include "ezskiros/planner/collision_checker.hpp"
#include "ezskiros/sim/ode_geometry.hpp"
#include "ezskiros/sim/scene_spec.hpp"

namespace ezs::sim {

class OdeCollisionChecker : public planner::CollisionChecker {
 public:
  /// The fingers start open (the arm's finger_travel(), as the simulation starts): set_finger_opening follows them.
  OdeCollisionChecker(const planner::ArmModel& arm, const SceneSpec& scene);
  ~OdeCollisionChecker() override;
  OdeCollisionChecker(const OdeCollisionChecker&) = delete;
  OdeCollisionChecker& operator=(const OdeCollisionChecker&) = delete;

  [[nodiscard]] bool in_collision(const planner::Joints& q) const override;
  [[nodiscard]] std::string describe(const planner::Joints& q) const override;
  /// The two links of the arm the first contact at q is between (describe's), when it is between two of them;
  /// else nothing.
  [[nodiscard]] std::optional<std::pair<int, int>> self_contact(const planner::Joints& q) const;

  /// Moves scene object `id` (it moved in the simulation); ignores it entirely when `present` is false.
  void update_object(const std::string& id, const Eigen::Isometry3d& pose, bool present = true);
  /// The object travels with the gripper (held at `in_tcp`, its pose in the tcp frame): it is checked as part of
  /// the arm, and not against the fingers holding it. std::nullopt: nothing held.
  void hold(std::optional<std::string> id, const Eigen::Isometry3d& in_tcp = Eigen::Isometry3d::Identity());
  void set_finger_opening(double opening) { finger_ = opening; }

 private:
  const planner::ArmModel& arm_;
  SceneSpec scene_;
  MeshData meshes_;  // destroyed after the space (its destructor runs first), as ODE needs
  dSpaceID space_ = nullptr;
  std::vector<std::pair<dGeomID, planner::Shape>> arm_geoms_;  // with the shape's link-relative origin
  std::vector<int> arm_geom_link_;
  std::vector<bool> fixed_to_world_;  // by link: no joint moves it (the base)
  std::vector<dGeomID> object_geoms_;
  std::deque<GeomOwner> owners_;
  double finger_;
  int held_ = -1;
  Eigen::Isometry3d held_in_tcp_ = Eigen::Isometry3d::Identity();

  void place(const planner::Joints& q) const;
  /// The first colliding pair at q, as two owner pointers (null if none).
  [[nodiscard]] std::pair<const GeomOwner*, const GeomOwner*> first_contact(const planner::Joints& q) const;
};

}  // namespace ezs::sim
