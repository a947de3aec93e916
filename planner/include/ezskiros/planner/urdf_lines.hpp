// Where the parts of a URDF are written. urdfdom keeps no lines, so the robot's errors find theirs here: the
// description is read once more with libxml2 (ontology/xml_lines.hpp: the network refused, no external entity,
// lines past 65,535 kept), by the names urdfdom gives the links and joints.
#pragma once

#include <map>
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

/// The lines of one <link>'s parts; each is the link's own line where the part is not written.
struct UrdfLinkLines {
  int link = 0;
  int mass = 0, inertia = 0, inertial_origin = 0;
  /// Each <collision>, in the order written (urdfdom's collision_array): its shape element and its <origin>.
  struct Collision {
    int shape = 0, origin = 0;
  };
  std::vector<Collision> collisions;
};

/// The lines of one <joint>'s parts; each is the joint's own line where the part is not written.
struct UrdfJointLines {
  int joint = 0, origin = 0, axis = 0, limit = 0;
  /// The links it joins, as written: the tree is checked before urdfdom builds it (urdf_as_written.cpp).
  std::string parent, child;
};

struct UrdfLines {
  int robot = 0;  // the root element
  /// By name. A name written twice (which urdfdom refuses) has the lines of its second element.
  std::map<std::string, UrdfLinkLines> links;
  std::map<std::string, UrdfJointLines> joints;
  std::vector<UrdfMesh> meshes;  // every mesh reference, collision and visual, in the order written
  /// The first thing of xacro's (an element in its namespace, a ${...} or $(...) in an attribute), and its line:
  /// a xacro file is what a ROS package holds, and it is a URDF only once expanded.
  std::string xacro;
  int xacro_line = 0;

  /// The lines of the link or joint `name`; the robot's line for a name not written.
  [[nodiscard]] UrdfLinkLines link(const std::string& name) const;
  [[nodiscard]] UrdfJointLines joint(const std::string& name) const;
  /// The line of the first name quoted ('a' or [a]) in `message` that a link or joint has, else 0: where
  /// urdfdom's "link 'a' is not unique" or "Joint [j] is of type REVOLUTE but ..." is.
  [[nodiscard]] int named_in(const std::string& message) const;
};

/// The lines of the URDF `text`, read from `path`. Throws ontology::InputError naming the file and line when it
/// is not well-formed XML.
UrdfLines read_urdf_lines(const std::string& text, const std::string& path);

}  // namespace ezs::planner
