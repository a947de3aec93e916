// Where the scene's shapes overlap as the scene places them. ODE pushes a dynamic object out of what it is inside
// as the simulation starts (a cup sunk 5 cm into the table jumps out of it, and the pick then closes on nothing),
// so the launch reads this (library/overlap_checks.cpp, overlap) before anything moves.
#pragma once

#include <cstddef>
#include <vector>

#include "ezskiros/sim/scene_spec.hpp"

namespace ezs::sim {

struct Overlap {
  std::size_t a = 0, b = 0;  // indices into the scene's objects, a < b
  double depth = 0;          // m: how far one is inside the other (ODE's deepest contact; 0: no contact)
  /// The object whose centre is inside the other (a or b), or -1. ODE's cylinder-box test finds no contact then (a
  /// cup standing inside a wall), and the simulation cannot push them apart.
  long centre_of = -1;
};

struct Overlaps {
  std::vector<Overlap> first;  // by a, then b
  std::size_t total = 0;       // how many there are, `first` or not
};

/// The pairs of the scene's objects, one of them at least dynamic (static shapes never move each other), that
/// overlap deeper than `tolerance`, or where the centre of one is inside the other by more than `tolerance`; the
/// first `most` of them kept. The shapes are hashed in space, so a pair is
/// tested only where their bounds meet.
Overlaps overlaps(const SceneSpec& scene, double tolerance, std::size_t most);

}  // namespace ezs::sim
