// What the planner needs to know about collisions: the planner depends on this interface, not on the
// simulation (sim/ implements it with ODE geometry).
#pragma once

#include <string>

#include "ezskiros/planner/arm_model.hpp"

namespace ezs::planner {

class CollisionChecker {
 public:
  virtual ~CollisionChecker() = default;
  /// The arm at `q` touches the world, or two non-adjacent links touch.
  [[nodiscard]] virtual bool in_collision(const Joints& q) const = 0;
  /// What touches what at `q` ("wrist_3_link and skiros:Obstacle-8"), empty if nothing.
  [[nodiscard]] virtual std::string describe(const Joints& q) const = 0;
};

}  // namespace ezs::planner
