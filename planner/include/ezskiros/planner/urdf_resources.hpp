// The files a URDF names (its meshes) and where they are: `package://NAME/path` on the package search path
// (`--package-path DIR`, then ROS_PACKAGE_PATH, as ROS resolves it: DIR/NAME/path), `file:///abs/path`, or a
// path relative to the URDF's own directory. Read with libxml2 so that each reference keeps its line.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace ezs::planner {

/// One <mesh filename="..."> of a URDF.
struct UrdfMesh {
  std::string link;      // the <link> it belongs to
  std::string filename;  // as written
  int line = 0;
  bool collision = false;  // under <collision> (else <visual>)
};

/// Every mesh reference of the URDF file `path`. Throws std::runtime_error naming the file when it is not XML.
std::vector<UrdfMesh> urdf_meshes(const std::string& path);

/// Where `uri` is: a file that exists, or nothing. `urdf_dir` resolves relative paths.
std::optional<std::string> resolve_resource(const std::string& uri, const std::string& urdf_dir,
                                            const std::vector<std::string>& package_paths);

/// The directories of ROS_PACKAGE_PATH (colon-separated; empty when it is unset).
std::vector<std::string> ros_package_path();

}  // namespace ezs::planner
