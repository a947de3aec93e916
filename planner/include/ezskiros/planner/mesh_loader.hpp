// Collision meshes from files (STL, COLLADA and the other formats Assimp reads), as triangles for the planner's
// checks and the simulation (ODE triangle meshes).
#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "ezskiros/planner/arm_model.hpp"

namespace ezs::planner {

/// At most this many triangles in one collision mesh: a real arm link has thousands; more is no link's
/// collision geometry, and would make every collision check slow (docs/hardening.md, "Limits").
inline constexpr std::size_t kMaxMeshTriangles = 200000;
/// And at most this many bytes of file, checked before Assimp reads it all into memory.
inline constexpr std::uintmax_t kMaxMeshBytes = 64u << 20;
/// And its reading takes at most this long (wall clock): 64 MiB of STL reads in about a second.
inline constexpr unsigned kMeshReadSeconds = 30;
/// And it maps at most this much memory (MiB) beyond what the process had: a file of at most kMaxMeshBytes that
/// needs more names counts it does not hold (a 1 KiB COLLADA file made Assimp ask for 3, then 12 GiB: found by the
/// mesh fuzz target).
inline constexpr std::size_t kMeshReadMemoryMiB = 1024;

/// Every triangle of the file at `path`, scaled by `scale`: an STL, COLLADA (.dae, read z up as ROS does) or OBJ
/// file, by its extension, read by that format's importer only. Throws std::runtime_error naming the file when it
/// is of another format, cannot be read, has no triangles, is past kMaxMeshBytes or kMaxMeshTriangles, names a
/// vertex it lacks or a vertex that is not a finite point. Assimp reads the file in a child process: where it
/// crashes, takes over kMeshReadSeconds or needs over kMeshReadMemoryMiB, that is the error too (the caller goes on).
TriangleMesh load_mesh(const std::string& path, const Eigen::Vector3d& scale);

}  // namespace ezs::planner
