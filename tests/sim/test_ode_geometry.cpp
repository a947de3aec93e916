// sim/ode_geometry.hpp: geoms placed at a pose collide as the pose says.
#include <doctest/doctest.h>

#include "ezskiros/sim/ode_geometry.hpp"

using ezs::planner::Shape;

namespace {
Shape box(double x, double y, double z) {
  Shape s;
  s.size = {x, y, z};
  return s;
}
}  // namespace

TEST_CASE("place_geom: a box turned by a rotation a rounding off orthogonal still collides with one it overlaps") {
  ezs::sim::ensure_ode();
  ezs::sim::MeshData meshes;
  dGeomID block = ezs::sim::make_geom(nullptr, box(0.04, 0.04, 0.04), meshes);
  dGeomID finger = ezs::sim::make_geom(nullptr, box(0.01, 0.02, 0.05), meshes);
  Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
  at.translation() = Eigen::Vector3d(0.5, 0, 0.5);
  ezs::sim::place_geom(block, at);
  // Half a turn about x, as the product of the tool's frames left it: -3.45e-29 where the exact rotation has 0.
  // Given as a matrix, ODE 0.16's box-box test found no contact for the finger 1.5 cm into the block.
  Eigen::Isometry3d turned = Eigen::Isometry3d::Identity();
  turned.linear() << 1, 0, 0, 0, -1, 0, 0, -3.45127e-29, -1;
  turned.translation() = Eigen::Vector3d(0.51, 0, 0.515);
  ezs::sim::place_geom(finger, turned);
  dContactGeom contact;
  CHECK(dCollide(finger, block, 1, &contact, sizeof contact) == 1);
  // And it still finds none where there is none: the finger 1 cm clear of the block.
  turned.translation() = Eigen::Vector3d(0.535, 0, 0.515);
  ezs::sim::place_geom(finger, turned);
  CHECK(dCollide(finger, block, 1, &contact, sizeof contact) == 0);
  dGeomDestroy(finger);
  dGeomDestroy(block);
}
