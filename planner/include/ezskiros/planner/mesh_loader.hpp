// Collision meshes from files (STL, COLLADA and the other formats Assimp reads), as triangles for the planner's
// checks and the simulation (ODE triangle meshes).
#pragma once

#include <string>

#include <Eigen/Core>

#include "ezskiros/planner/arm_model.hpp"

namespace ezs::planner {

/// At most this many triangles in one collision mesh: a real arm link has thousands; more is no link's
/// collision geometry, and would make every collision check slow (docs/hardening.md, "Limits").
inline constexpr std::size_t kMaxMeshTriangles = 200000;

/// Every triangle of the file at `path`, scaled by `scale`. Throws std::runtime_error naming the file when
/// it cannot be read, has no triangles or has more than kMaxMeshTriangles.
TriangleMesh load_mesh(const std::string& path, const Eigen::Vector3d& scale);

}  // namespace ezs::planner
