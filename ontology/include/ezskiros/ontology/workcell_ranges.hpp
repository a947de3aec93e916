// What the simulated workcell can hold: the ranges the scene's values (skills/runtime/src/scene_value_checks.cpp)
// and the robot's (a URDF's, planner/src/urdf_values.cpp) are checked against before ODE or the planner sees
// them. ODE aborts on what is far outside (a 1e-300 kg cup, a link 1e300 m away, a zero joint axis: its
// normalisations assert), so both refuse it with the line, by these same figures (docs/troubleshooting.md, from
// #size-out-of-range; docs/hardening.md).
#pragma once

namespace ezs::ontology::workcell {

/// A size (a box's side, a cylinder's radius or length, a sphere's radius), in metres: 0.1 mm to 100 m.
inline constexpr double min_size = 1e-4, max_size = 100;
/// A weight, in kilograms: 0.1 g to 10 t (a URDF link may weigh nothing: a frame).
inline constexpr double min_weight = 1e-4, max_weight = 1e4;
/// A position, in metres from the world's origin (the scene) or from the parent link's frame (a URDF).
inline constexpr double max_position = 1e4;
/// An entry of an inertia tensor, in kg m^2: the heaviest body of the largest size.
inline constexpr double max_inertia = max_weight * max_size * max_size;
/// A joint's travel (its limits), in radians or metres from its zero.
inline constexpr double max_joint_travel = 1e4;

}  // namespace ezs::ontology::workcell
