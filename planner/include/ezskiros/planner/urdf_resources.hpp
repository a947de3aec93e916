// The files a URDF names (its meshes) and where they are: `package://NAME/path` on the package search path
// (`--package-path DIR`, then ROS_PACKAGE_PATH, as ROS resolves it: DIR/NAME/path), `file:///abs/path`, or a
// path relative to the URDF's own directory. The references themselves, with their lines: urdf_lines.hpp.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace ezs::planner {

/// Where `uri` is: a file that exists, or nothing. `urdf_dir` resolves relative paths.
std::optional<std::string> resolve_resource(const std::string& uri, const std::string& urdf_dir,
                                            const std::vector<std::string>& package_paths);

/// The directories of ROS_PACKAGE_PATH (colon-separated; empty when it is unset).
std::vector<std::string> ros_package_path();

}  // namespace ezs::planner
