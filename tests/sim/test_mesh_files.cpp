// Mesh files as input: the three formats a URDF's collision meshes come in, each read by its own importer only,
// and what is refused (other formats, a file whose content is not its extension's format), naming the file.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "ezskiros/planner/mesh_loader.hpp"

namespace {
const char* kTetrahedronStl =
    "solid t\n"
    "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\n"
    "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 1\nendloop\nendfacet\n"
    "facet normal -1 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 0 1 0\nendloop\nendfacet\n"
    "facet normal 1 1 1\nouter loop\nvertex 1 0 0\nvertex 0 1 0\nvertex 0 0 1\nendloop\nendfacet\n"
    "endsolid t\n";
const char* kTetrahedronObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

std::string written(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / ("ezs_mesh_" + name)).string();
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& path) {
  try {
    (void)ezs::planner::load_mesh(path, Eigen::Vector3d::Ones());
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("an ASCII STL and an OBJ tetrahedron: four triangles, scaled") {
  for (const auto& file : {std::pair{"t.stl", kTetrahedronStl}, std::pair{"t.OBJ", kTetrahedronObj}}) {
    const std::string name = file.first;  // clang++ 14 cannot capture a structured binding (CAPTURE)
    CAPTURE(name);
    const auto m = ezs::planner::load_mesh(written(name, file.second), Eigen::Vector3d(2, 1, 1));
    CHECK(m.triangles.size() == 4 * 3);
    CHECK(m.max == Eigen::Vector3d(2, 1, 1));
    CHECK(m.min == Eigen::Vector3d(0, 0, 0));
  }
}

TEST_CASE("other formats are refused before any importer reads them, naming the file") {
  const std::string ply = written("t.ply", "ply\nformat ascii 1.0\nelement vertex 0\nend_header\n");
  CHECK(error_of(ply) == ply + ": a collision mesh is an STL, COLLADA (.dae) or OBJ file");
  const std::string none = written("mesh", kTetrahedronStl);
  CHECK(error_of(none) == none + ": a collision mesh is an STL, COLLADA (.dae) or OBJ file");
}

TEST_CASE("a file whose content is not its extension's format is refused: no other importer guesses at it") {
  // OBJ text named .dae: the OBJ importer would read it; the COLLADA importer, the only one asked, does not.
  const std::string dae = written("obj.dae", kTetrahedronObj);
  const std::string error = error_of(dae);
  CHECK(error.rfind(dae + ": cannot read the mesh: ", 0) == 0);
}

TEST_CASE("a vertex that is not a finite point is refused (ODE and Qhull would compute with it)") {
  const std::string nan = written("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
  CHECK(error_of(nan) == nan + ": vertex 1 of mesh 0 is not a finite point");
  // Past a float's range (Assimp reads floats): infinite.
  const std::string huge = written("huge.obj", "v 0 0 0\nv 0 1e39 0\nv 0 1 0\nf 1 2 3\n");
  CHECK(error_of(huge) == huge + ": vertex 1 of mesh 0 is not a finite point");
}

TEST_CASE("a file that crashes Assimp is an error naming it, and the caller goes on (the reader runs in a child)") {
  // Found by the mesh fuzz target: a COLLADA float_array without its count, and a triangle naming a fifth vertex
  // of four. Assimp 5.2 dereferences null on it.
  const std::string crash = EZS_BAD_INPUTS "/fuzz/mesh_collada_null_deref.dae";
  const std::string error = error_of(crash);
  CAPTURE(error);
  CHECK(error.rfind(crash + ": the mesh reader (Assimp) crashed on this file (", 0) == 0);
  CHECK(error.find("): it is no mesh ezskiros can read") != std::string::npos);
  // This process is unharmed: the next file reads.
  CHECK(ezs::planner::load_mesh(written("after.obj", kTetrahedronObj), Eigen::Vector3d::Ones()).triangles.size() == 12);
}

#if defined(__SANITIZE_ADDRESS__)
#define EZS_TEST_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define EZS_TEST_SANITIZED 1
#endif
#endif

TEST_CASE("a file that makes Assimp ask for gigabytes is an error naming it (the reader's memory is capped)") {
  // Found by the mesh fuzz target: a 1 KiB COLLADA file with a stray byte in a triangle's indices, for which
  // Assimp 5.2 asks for 3 GiB, then 12.
  const std::string runaway = EZS_BAD_INPUTS "/fuzz/mesh_collada_runaway_allocation.dae";
  const std::string error = error_of(runaway);
  CAPTURE(error);
#ifndef EZS_TEST_SANITIZED
  CHECK(error == runaway + ": the mesh reader (Assimp) needs over " + std::to_string(ezs::planner::kMeshReadMemoryMiB) +
                     " MiB for this file (it names more than the file holds): it is no mesh ezskiros can read");
#else
  // Under a sanitizer a failed allocation ends the reader instead of throwing.
  CHECK(error.rfind(runaway + ": the mesh reader (Assimp) crashed on this file (exit 4)", 0) == 0);
#endif
  CHECK(ezs::planner::load_mesh(written("after_runaway.obj", kTetrahedronObj), Eigen::Vector3d::Ones())
            .triangles.size() == 12);
}

TEST_CASE("a triangle that names a vertex the mesh lacks is refused (ODE would read past the vertices)") {
  const std::string bad = written("bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n");
  const std::string error = error_of(bad);
  // Assimp's OBJ importer refuses the face itself; a reader that passed it on is caught by the check.
  CHECK(error.rfind(bad + ": ", 0) == 0);
}
