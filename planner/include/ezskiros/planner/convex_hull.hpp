// The convex hull of a collision mesh (Qhull), for arms whose links are collided as convex polyhedra instead of
// triangle meshes (ArmModel::use_convex_hulls; docs/sim-planner.md compares the two).
#pragma once

#include "ezskiros/planner/arm_model.hpp"

namespace ezs::planner {

/// The convex hull of the mesh's vertices: its vertices, and triangles wound counter-clockwise seen from outside
/// (their normals point out). Throws std::runtime_error when the vertices span no volume (a flat mesh).
TriangleMesh convex_hull(const TriangleMesh& mesh);

}  // namespace ezs::planner
