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

dGeomID MeshData::add_convex(dSpaceID space, const planner::TriangleMesh& hull) {
  static_assert(sizeof(dReal) == sizeof(double), "ODE in double precision reads the hull's vertices in place");
  auto c = std::make_unique<Convex>();
  const auto& v = hull.vertices;
  for (std::size_t t = 0; t + 2 < hull.triangles.size(); t += 3) {
    auto at = [&](std::size_t k) {
      const std::size_t i = 3 * hull.triangles[t + k];
      return Eigen::Vector3d(v[i], v[i + 1], v[i + 2]);
    };
    const Eigen::Vector3d n = (at(1) - at(0)).cross(at(2) - at(0)).normalized();
    c->planes.insert(c->planes.end(), {n.x(), n.y(), n.z(), n.dot(at(0))});
    c->polygons.insert(c->polygons.end(), {3u, hull.triangles[t], hull.triangles[t + 1], hull.triangles[t + 2]});
  }
  dGeomID g = dCreateConvex(space, c->planes.data(), static_cast<unsigned>(c->planes.size() / 4), v.data(),
                            static_cast<unsigned>(v.size() / 3), c->polygons.data());
  convex_.push_back(std::move(c));
  return g;
}

dGeomID make_geom(dSpaceID space, const planner::Shape& shape, MeshData& meshes) {
  switch (shape.kind) {
    case planner::Shape::Kind::convex:
      return meshes.add_convex(space, *shape.mesh);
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
  // As a unit quaternion, from which ODE builds an orthogonal matrix itself (as dBodySetRotation does). ODE's
  // box-box test takes a geom's matrix as given, and one that a product of rotations leaves a rounding off
  // orthogonal (-3.45e-29 where a half turn about x has 0) made it miss boxes that overlap: a gripper's finger
  // inside a block, about one orientation in a thousand near the axes (tests/sim/test_tool_clearance.cpp).
  const Eigen::Quaterniond q = Eigen::Quaterniond(pose.linear()).normalized();
  const dQuaternion wxyz = {q.w(), q.x(), q.y(), q.z()};
  dGeomSetQuaternion(g, wxyz);
}

dGeomID make_object_geom(dSpaceID space, const SceneSpec& scene, std::size_t o, MeshData& meshes,
                         std::deque<GeomOwner>& owners) {
  const ObjectSpec& object = scene.objects[o];
  dGeomID g = make_geom(space, object.shape, meshes);
  place_geom(g, object.shape.origin);
  owners.push_back({GeomOwner::Kind::object, -1, static_cast<int>(o), object.label.empty() ? object.id : object.label});
  dGeomSetData(g, &owners.back());
  return g;
}

}  // namespace ezs::sim
