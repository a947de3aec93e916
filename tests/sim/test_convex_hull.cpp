// Collision meshes as convex hulls (Qhull): the hull of a known point set, and the real UR5's links as ODE
// convex geoms against a box and a cylinder (ODE collides convex geoms with both through libccd).
#include <doctest/doctest.h>

#include <filesystem>
#include <set>
#include <stdexcept>

#include "ezskiros/planner/arm_model.hpp"
#include "ezskiros/planner/convex_hull.hpp"
#include "ezskiros/sim/ode_collision_checker.hpp"

using ezs::planner::ArmModel;
using ezs::planner::TriangleMesh;

namespace {
const std::string kRobots = EZS_ROBOTS_DIR;
const std::string kUr5 = kRobots + "/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf";

Eigen::Vector3d vertex(const TriangleMesh& m, std::uint32_t i) {
  return {m.vertices[3 * i], m.vertices[3 * i + 1], m.vertices[3 * i + 2]};
}

/// Every point of `points`, moved by `to_hull`, is inside or on every face of `hull` (faces wound
/// counter-clockwise from outside).
bool contains(const TriangleMesh& hull, const TriangleMesh& points,
              const Eigen::Isometry3d& to_hull = Eigen::Isometry3d::Identity()) {
  for (std::size_t t = 0; t < hull.triangles.size(); t += 3) {
    const Eigen::Vector3d a = vertex(hull, hull.triangles[t]), b = vertex(hull, hull.triangles[t + 1]),
                          c = vertex(hull, hull.triangles[t + 2]);
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    for (std::uint32_t i = 0; i < points.vertices.size() / 3; ++i)
      if (n.dot(to_hull * vertex(points, i) - a) > 1e-9) return false;
  }
  return true;
}

ezs::sim::SceneSpec one_object(ezs::planner::Shape::Kind kind, const Eigen::Vector3d& size, const Eigen::Vector3d& at) {
  ezs::sim::SceneSpec scene;
  ezs::planner::Shape s;
  s.kind = kind;
  s.size = size;
  s.origin.translation() = at;
  scene.objects.push_back({"thing", s, 0.0, "thing"});
  return scene;
}
}  // namespace

TEST_CASE("the convex hull of a cube's corners and its centre: the 8 corners, 12 outward triangles, closed") {
  TriangleMesh cube;
  for (int i = 0; i < 8; ++i)
    cube.vertices.insert(cube.vertices.end(), {double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  cube.vertices.insert(cube.vertices.end(), {0.5, 0.5, 0.5});
  const TriangleMesh hull = ezs::planner::convex_hull(cube);
  CHECK(hull.vertices.size() == 8 * 3);
  CHECK(hull.triangles.size() == 12 * 3);
  CHECK(contains(hull, cube));
  // Closed: every edge is shared by two triangles, once in each direction.
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (std::size_t t = 0; t < hull.triangles.size(); t += 3)
    for (int k = 0; k < 3; ++k) CHECK(edges.emplace(hull.triangles[t + k], hull.triangles[t + (k + 1) % 3]).second);
  for (const auto& [a, b] : edges) CHECK(edges.count({b, a}) == 1);
  CHECK(hull.min == Eigen::Vector3d(0, 0, 0));
  CHECK(hull.max == Eigen::Vector3d(1, 1, 1));
}

TEST_CASE("a flat mesh has no convex hull: said, not crashed") {
  TriangleMesh flat;
  flat.vertices = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  flat.triangles = {0, 1, 2, 1, 3, 2};
  CHECK_THROWS_WITH_AS(ezs::planner::convex_hull(flat), "the mesh's vertices span no volume (Qhull status 2)",
                       std::runtime_error);
}

TEST_CASE("the UR5's links as convex hulls: each contains its mesh, and ODE collides them with boxes and cylinders") {
  if (!std::filesystem::exists(kUr5)) {
    MESSAGE("../shared/robots is absent: skipped");
    return;
  }
  const ArmModel meshes = ArmModel::from_urdf(kUr5, "tool0", {kRobots});
  ArmModel hulls = meshes;
  hulls.use_convex_hulls();
  for (std::size_t l = 0; l < meshes.links().size(); ++l)
    for (std::size_t s = 0; s < meshes.links()[l].shapes.size(); ++s) {
      const auto& mesh = meshes.links()[l].shapes[s];
      const auto& hull = hulls.links()[l].shapes[s];
      if (mesh.kind != ezs::planner::Shape::Kind::mesh) continue;
      CAPTURE(meshes.links()[l].name);
      REQUIRE(hull.kind == ezs::planner::Shape::Kind::convex);
      // The hull is about its own centre, inside it (ODE's convex geoms need their origin inside).
      CHECK(contains(*hull.mesh, *mesh.mesh, hull.origin.inverse() * mesh.origin));
      CHECK(contains(*hull.mesh, TriangleMesh{{0, 0, 0}, {}, {}, {}}));
      CHECK(hull.mesh->triangles.size() < mesh.mesh->triangles.size());
      CHECK((hull.origin * hull.mesh->max - mesh.origin * mesh.mesh->max).norm() < 1e-9);
    }
  ezs::planner::Joints q(6);
  q << 0, -1.57, 0, -1.57, 0, 0;  // the upper arm and the forearm straight up
  const auto frames = hulls.link_frames(q);
  std::size_t upper = 0;
  while (hulls.links()[upper].name != "upper_arm_link") ++upper;
  const auto& shape = hulls.links()[upper].shapes.front();
  const Eigen::Vector3d centre = frames[upper] * shape.origin * ((shape.mesh->min + shape.mesh->max) / 2);
  using Kind = ezs::planner::Shape::Kind;
  for (const Kind kind : {Kind::box, Kind::cylinder}) {
    CAPTURE(static_cast<int>(kind));
    const Eigen::Vector3d size = kind == Kind::box ? Eigen::Vector3d(0.05, 0.05, 0.05) : Eigen::Vector3d(0.03, 0.05, 0);
    const ezs::sim::OdeCollisionChecker inside(hulls, one_object(kind, size, centre));
    const ezs::sim::OdeCollisionChecker beside(hulls, one_object(kind, size, centre + Eigen::Vector3d(0.4, 0.4, 0)));
    CHECK(inside.in_collision(q));
    CHECK(inside.describe(q).find("upper_arm_link") != std::string::npos);
    CHECK_FALSE(beside.in_collision(q));
  }
}
