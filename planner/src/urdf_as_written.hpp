// What is refused of a URDF as written, before urdfdom reads it: a xacro file not yet expanded, joints that form
// no tree, and the limits on its links and collision shapes (ontology/limits.hpp). urdfdom would read a xacro
// file for its consequences, loop for ever on (or leak) joints that form no tree, and take its time on any
// number of links.
#pragma once

#include <string>

#include "ezskiros/planner/urdf_lines.hpp"

namespace ezs::planner {

/// Throws ontology::InputError naming `path` and the line.
void refuse_as_written(const UrdfLines& lines, const std::string& path);

}  // namespace ezs::planner
