// ODE geometry shared by the simulation and the collision checker: primitive shapes as geoms, and which
// pairs may touch (adjacent links never; the arm, its fingers and the world otherwise).
#pragma once

#include <ode/ode.h>

#include <string>

#include "ezskiros/planner/arm_model.hpp"

namespace ezs::sim {

/// What a geom belongs to (dGeomSetData points at one of these).
struct GeomOwner {
  enum class Kind { arm, object } kind = Kind::arm;
  int link = -1;     // arm: link index
  int object = -1;   // object: index in the scene spec
  std::string name;  // link name or element id
};

/// A geom for `shape` in `space` (placed later by the caller).
dGeomID make_geom(dSpaceID space, const planner::Shape& shape);

/// Sets a geom's world pose.
void place_geom(dGeomID g, const Eigen::Isometry3d& pose);

/// ODE needs one initialisation per process; safe to call repeatedly.
void ensure_ode();

}  // namespace ezs::sim
