// Which pairs of a robot's links are never checked against each other, from the robot's SRDF (the semantic robot
// description MoveIt's setup assistant writes beside a URDF): its <disable_collisions>, <enable_collisions> and
// <disable_default_collisions> elements. A robot whose links touch by design (a cable guide on the upper arm
// against the forearm, a camera bracket against the flange) is in collision everywhere without them
// (docs/sim-planner.md#links-that-touch-by-design). The SRDF's groups, states and end effectors are read by
// nothing here: the chain and the tip come from the URDF (--tip).
#pragma once

#include <string>
#include <vector>

namespace ezs::planner {

/// One collision rule of an SRDF, in the order written.
struct SrdfCollisionRule {
  enum class Kind {
    disable,         // <disable_collisions link1 link2>: the pair is never checked
    enable,          // <enable_collisions link1 link2>: the pair is checked, whatever a default says
    disable_default  // <disable_default_collisions link>: the link is checked against no other, unless enabled
  };
  Kind kind = Kind::disable;
  std::string link1, link2;  // disable_default: link1 only
  int line = 0;
};

struct Srdf {
  std::string path;
  std::string robot;  // <robot name>: the URDF's robot it was written for
  int robot_line = 0;
  std::vector<SrdfCollisionRule> rules;
};

/// Reads the SRDF `path`. Throws ontology::InputError naming the file and the line when it cannot be read, is not
/// well-formed XML (ontology::read_xml: no network, no external entity), its root is not <robot>, or a collision
/// rule lacks a link it needs. Which links it names exist is the arm's to say (ArmModel::ignore_collisions).
Srdf read_srdf(const std::string& path);

}  // namespace ezs::planner
