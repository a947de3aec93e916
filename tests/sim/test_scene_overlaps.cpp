// sim::overlaps: the scene's shapes that start inside one another, one of them dynamic.
#include <doctest/doctest.h>

#include "ezskiros/sim/scene_overlaps.hpp"
#include "workcell.hpp"

using ezs::sim::overlaps;
using ezs::sim::SceneSpec;
using ezs_test::box;

namespace {
ezs::planner::Shape cylinder(double radius, double length, Eigen::Vector3d at) {
  ezs::planner::Shape s;
  s.kind = ezs::planner::Shape::Kind::cylinder;
  s.size = {radius, length, 0};
  s.origin.translation() = at;
  return s;
}
}  // namespace

TEST_CASE("overlaps: a cup sunk into the table, not one standing on it, nor static shapes in each other") {
  SceneSpec scene;
  scene.objects.push_back({"table", box(1.2, 0.8, 0.05, {0.5, 0, -0.025}), 0, ""});
  scene.objects.push_back({"wall", box(0.3, 0.04, 0.4, {0.45, 0, 0.19}), 0, ""});  // 1 cm into the table: static
  scene.objects.push_back({"standing", cylinder(0.03, 0.1, {0.45, 0.3, 0.05}), 0.2, ""});
  scene.objects.push_back({"sunk", cylinder(0.03, 0.1, {0.45, -0.3, 0.02}), 0.2, ""});
  scene.objects.push_back({"barely", cylinder(0.03, 0.1, {0.2, -0.3, 0.047}), 0.2, ""});  // 3 mm: within tolerance
  const auto found = overlaps(scene, 0.005, 10);
  REQUIRE(found.first.size() == 1);
  CHECK(found.total == 1);
  CHECK(found.first[0].a == 0);
  CHECK(found.first[0].b == 3);
  CHECK(found.first[0].depth == doctest::Approx(0.03).epsilon(0.01));
  CHECK(found.first[0].centre_of == -1);
}

TEST_CASE("overlaps: a cylinder standing inside a box, where ODE finds no contact, by its centre") {
  SceneSpec scene;
  scene.objects.push_back({"wall", box(0.1, 0.05, 0.35, {0.45, 0, 0.175}), 0, ""});
  scene.objects.push_back({"cup", cylinder(0.03, 0.1, {0.45, 0, 0.05}), 0.2, ""});
  // And a box that holds a sphere's centre, the dynamic one the larger.
  scene.objects.push_back({"ball", box(0.01, 0.01, 0.01, {2, 2, 2}), 0, ""});
  ezs::planner::Shape ball;
  ball.kind = ezs::planner::Shape::Kind::sphere;
  ball.size = {0.2, 0, 0};
  ball.origin.translation() = Eigen::Vector3d(2, 2, 2);
  scene.objects.push_back({"shell", ball, 1.0, ""});
  const auto found = overlaps(scene, 0.005, 10);
  REQUIRE(found.first.size() == 2);
  CHECK(found.first[0].a == 0);
  CHECK(found.first[0].b == 1);
  CHECK(found.first[0].centre_of == 1);
  CHECK(found.first[1].a == 2);
  CHECK(found.first[1].b == 3);
  CHECK(found.first[1].centre_of == 2);
}

TEST_CASE("overlaps: the first `most` by index are kept, and all of them counted") {
  SceneSpec scene;
  scene.objects.push_back({"table", box(1.2, 0.8, 0.05, {0.5, 0, -0.025}), 0, ""});
  for (int i = 0; i < 40; ++i)  // forty cups sunk 3 cm into the table, 10 cm apart
    scene.objects.push_back(
        {"cup" + std::to_string(i), cylinder(0.03, 0.1, {0.0 + 0.1 * (i % 10), -0.3 + 0.2 * (i / 10), 0.02}), 0.2, ""});
  const auto found = overlaps(scene, 0.005, 3);
  CHECK(found.total == 40);
  REQUIRE(found.first.size() == 3);
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(found.first[k].a == 0);
    CHECK(found.first[k].b == k + 1);
  }
}
