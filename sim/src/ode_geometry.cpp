#include "ezskiros/sim/ode_geometry.hpp"

#include <mutex>

namespace ezs::sim {

void ensure_ode() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
}

dGeomID make_geom(dSpaceID space, const planner::Shape& shape) {
  switch (shape.kind) {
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
