// A URDF's values against what the planner and the simulation can use (ontology/workcell_ranges.hpp), each
// refused with its line (urdf_lines.hpp). urdfdom reads any finite number: a zero joint axis, a negative box, a
// link 1e300 m away or a 1e300 kg link made ODE abort; a velocity limit of 0 timed a motion for ever; a lower
// limit above the upper one made the inverse kinematics sample outside any range.
#pragma once

#include <urdf_model/joint.h>
#include <urdf_model/link.h>

#include <string>

#include "ezskiros/planner/urdf_lines.hpp"

namespace ezs::planner {

/// The link's inertial values and its collision shapes' origins and sizes (a mesh's scale; its size once read:
/// check_mesh_extent).
void check_link_values(const urdf::Link& link, const UrdfLinkLines& lines, const std::string& path);

/// The joint's origin; when the arm model moves it (`moves`: a joint of the chain or a finger), its axis and
/// limits too.
void check_joint_values(const urdf::Joint& joint, bool moves, const UrdfJointLines& lines, const std::string& path);

/// A finger's joint (a sliding joint off the chain, checked by check_joint_values already): its upper limit above
/// its lower one, or the finger could not open.
void check_finger_travel(const urdf::Joint& joint, const UrdfJointLines& lines, const std::string& path);

/// A collision mesh of `link` as read and scaled: at most the largest size across.
void check_mesh_extent(double extent, const std::string& link, const std::string& filename, int line,
                       const std::string& path);

}  // namespace ezs::planner
