#include "ezskiros/sim/ode_geometry.hpp"

#include <mutex>

namespace ezs::sim {

void ensure_ode() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
}

MeshData::~MeshData() {
  for (dTriMeshDataID d : data_) dGeomTriMeshDataDestroy(d);
}

dTriMeshDataID MeshData::add(const planner::TriangleMesh& mesh) {
  static_assert(sizeof(dTriIndex) == sizeof(std::uint32_t), "ODE's triangle indices are 32-bit");
  dTriMeshDataID d = dGeomTriMeshDataCreate();
  // ODE reads the arrays in place: the mesh is shared and lives as long as the arm model.
  dGeomTriMeshDataBuildDouble(d, mesh.vertices.data(), 3 * sizeof(double), static_cast<int>(mesh.vertices.size() / 3),
                              mesh.triangles.data(), static_cast<int>(mesh.triangles.size()),
                              3 * sizeof(std::uint32_t));
  data_.push_back(d);
  return d;
}

dGeomID make_geom(dSpaceID space, const planner::Shape& shape, MeshData& meshes) {
  switch (shape.kind) {
    case planner::Shape::Kind::mesh:
      return dCreateTriMesh(space, meshes.add(*shape.mesh), nullptr, nullptr, nullptr);
    case planner::Shape::Kind::box:
      return dCreateBox(space, shape.size.x(), shape.size.y(), shape.size.z());
    case planner::Shape::Kind::cylinder:
      return dCreateCylinder(space, shape.size.x(), shape.size.y());
    case planner::Shape::Kind::sphere:
      return dCreateSphere(space, shape.size.x());
  }
  return nullptr;
}

void place_geom(dGeomID g, const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d p = pose.translation();
  dGeomSetPosition(g, p.x(), p.y(), p.z());
  const Eigen::Matrix3d r = pose.linear();
  dMatrix3 m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m[i * 4 + j] = r(i, j);
    m[i * 4 + 3] = 0;
  }
  dGeomSetRotation(g, m);
}

}  // namespace ezs::sim
