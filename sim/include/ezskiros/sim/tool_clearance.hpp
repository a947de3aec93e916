// Where the arm's tool fits: the links the chain's last joint carries (the flange, the gripper and its fingers),
// placed with the tool centre point at a pose, against the scene's objects. Whatever joint values put the tcp at
// that pose, these links are where this places them: what they touch there, every motion to that pose touches, so
// the planner cannot plan one. The launch reads it (library/reach_checks.cpp, pose-in-collision) before anything
// moves, where the planner would find it only when the task gets there.
#pragma once

#include <ode/ode.h>

#include <cstddef>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "ezskiros/planner/arm_model.hpp"
#include "ezskiros/sim/ode_geometry.hpp"
#include "ezskiros/sim/scene_spec.hpp"

namespace ezs::sim {

class ToolClearance {
 public:
  /// `arm` must outlive this; `scene` is read here.
  ToolClearance(const planner::ArmModel& arm, const SceneSpec& scene);
  ~ToolClearance();
  ToolClearance(const ToolClearance&) = delete;
  ToolClearance& operator=(const ToolClearance&) = delete;

  /// What the tool touches with the tcp at `tcp` (in the world) and the fingers `opening` open (0: closed), among
  /// the scene's objects `among` accepts (by index into the scene's objects): "finger_right touches
  /// skiros:Obstacle-8", the object of the lowest index first; empty if nothing.
  [[nodiscard]] std::string touches(const Eigen::Isometry3d& tcp, double opening,
                                    const std::function<bool(std::size_t)>& among) const;

 private:
  const planner::ArmModel& arm_;
  MeshData meshes_;                          // outlives the geoms (the destructor destroys them first), as ODE needs
  dSpaceID objects_ = nullptr;               // the scene's objects, hashed: a pose is checked against those near it
  std::vector<dGeomID> tool_geoms_;          // in no space: each is collided with the objects' space
  std::vector<planner::Shape> tool_shapes_;  // origin in the link's frame
  std::vector<int> tool_links_;              // the link of each tool geom
  std::deque<GeomOwner> owners_;             // the objects' names, for the description
};

}  // namespace ezs::sim
