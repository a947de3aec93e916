// libFuzzer: a URDF's collision mesh file (Assimp's STL, COLLADA and OBJ importers, then the project's own checks
// on size, vertices and triangles), and the convex hull of what it read (Qhull). The first byte picks the format.
// Assimp runs in load_mesh's child process, so its own crashes and runaway allocations (it found one of each:
// tests/bad_inputs/fuzz/mesh_collada_null_deref.dae, mesh_collada_runaway_allocation.dae) are errors here, as
// they are for a user; what this target guards is ezskiros's
// side: the child's answer, the checks, and Qhull on whatever a file holds.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>

#include "ezskiros/planner/convex_hull.hpp"
#include "ezskiros/planner/mesh_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* const formats[] = {"stl", "dae", "obj"};
  const std::string path = "/tmp/ezs_fuzz_mesh_" + std::to_string(::getpid()) + "." + formats[data[0] % 3];
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data + 1), static_cast<long>(size - 1));
  try {
    const ezs::planner::TriangleMesh m = ezs::planner::load_mesh(path, Eigen::Vector3d(1, 1, 1));
    if (m.vertices.size() >= 12) (void)ezs::planner::convex_hull(m);
  } catch (const std::runtime_error&) {
  }
  ::unlink(path.c_str());
  return 0;
}
