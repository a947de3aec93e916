// ODE geometry shared by the simulation and the collision checker: primitive shapes as geoms, and which
// pairs may touch (adjacent links never; the arm, its fingers and the world otherwise).
#pragma once

#include <ode/ode.h>

#include <cstddef>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "ezskiros/planner/arm_model.hpp"
#include "ezskiros/sim/scene_spec.hpp"

namespace ezs::sim {

/// What a geom belongs to (dGeomSetData points at one of these).
struct GeomOwner {
  enum class Kind { arm, object } kind = Kind::arm;
  int link = -1;     // arm: link index
  int object = -1;   // object: index in the scene spec
  std::string name;  // link name or element id
};

/// The triangle data of the mesh geoms, and the planes and polygons of the convex geoms, of one ODE space: it
/// must outlive them, so the owner of the space destroys the space first and this after it (declare it before the
/// space's handle).
class MeshData {
 public:
  MeshData() = default;
  MeshData(const MeshData&) = delete;
  MeshData& operator=(const MeshData&) = delete;
  ~MeshData();
  dTriMeshDataID add(const planner::TriangleMesh& mesh);
  /// A convex geom of a hull (triangles wound counter-clockwise seen from outside, planner/convex_hull.hpp).
  dGeomID add_convex(dSpaceID space, const planner::TriangleMesh& hull);

 private:
  std::vector<dTriMeshDataID> data_;
  struct Convex {
    std::vector<dReal> planes;       // a b c d per face: a x + b y + c z = d, (a, b, c) the outward unit normal
    std::vector<unsigned> polygons;  // per face: its vertex count (3), then its vertex indices
  };
  std::vector<std::unique_ptr<Convex>> convex_;  // ODE keeps pointers into them
};

/// A geom for `shape` in `space` (placed later by the caller); a mesh's triangles are kept in `meshes`.
dGeomID make_geom(dSpaceID space, const planner::Shape& shape, MeshData& meshes);

/// Sets a geom's world pose.
void place_geom(dGeomID g, const Eigen::Isometry3d& pose);

/// A static geom for the scene's object `o` in `space`, at the object's pose, its data an owner appended to
/// `owners` (named by the object's label, else its id).
dGeomID make_object_geom(dSpaceID space, const SceneSpec& scene, std::size_t o, MeshData& meshes,
                         std::deque<GeomOwner>& owners);

/// ODE needs one initialisation per process; safe to call repeatedly.
void ensure_ode();

}  // namespace ezs::sim
