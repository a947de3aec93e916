// What the simulation builds besides the arm: tables, shelves, obstacles (static) and objects (dynamic,
// with mass), each a primitive shape at a pose. The skill library fills it from the world model.
#pragma once

#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "ezskiros/planner/arm_model.hpp"

namespace ezs::sim {

struct ObjectSpec {
  std::string id;        // the world-model element id, for messages and poses
  planner::Shape shape;  // shape.origin: the object's pose in the world (its centre)
  double mass = 0;       // 0: static (a table, an obstacle)
  std::string label;     // shown in messages (a CURIE); the id if empty
};

struct SceneSpec {
  std::vector<ObjectSpec> objects;
};

}  // namespace ezs::sim
