// The test workcell of the sim/planner tests: a table, two spots at y = +-0.3, a wall between them, a cup.
#pragma once

#include "ezskiros/sim/scene_spec.hpp"

namespace ezs_test {

inline ezs::planner::Shape box(double x, double y, double z, Eigen::Vector3d at) {
  ezs::planner::Shape s;
  s.kind = ezs::planner::Shape::Kind::box;
  s.size = {x, y, z};
  s.origin.translation() = at;
  return s;
}

inline ezs::sim::SceneSpec workcell(bool with_cup = true) {
  ezs::sim::SceneSpec scene;
  scene.objects.push_back({"table", box(1.2, 0.8, 0.05, {0.5, 0, -0.025}), 0, ""});
  scene.objects.push_back({"wall", box(0.3, 0.04, 0.4, {0.45, 0, 0.2}), 0, ""});
  if (with_cup) {
    ezs::planner::Shape cup;
    cup.kind = ezs::planner::Shape::Kind::cylinder;
    cup.size = {0.03, 0.1, 0};
    cup.origin.translation() = Eigen::Vector3d(0.45, 0.3, 0.05);
    scene.objects.push_back({"cup", cup, 0.2, ""});
  }
  return scene;
}

/// A tool centre point pose pointing down at (x, y, z).
inline Eigen::Isometry3d down_at(double x, double y, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  t.translation() = Eigen::Vector3d(x, y, z);
  return t;
}

/// A comfortable elbow-up configuration to start from.
inline ezs::planner::Joints home() {
  ezs::planner::Joints q(6);
  q << 0.0, -1.2, 1.6, -1.97, -1.57, 0.0;
  return q;
}

}  // namespace ezs_test
