#include "urdf_as_written.hpp"

#include <filesystem>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/ontology/limits.hpp"

namespace ezs::planner {

namespace {

using ontology::InputError;

/// urdfdom builds the tree from the joints without asking whether it is one: a joint whose parent is its own
/// child, or joints round a loop, made every walk towards the root go round for ever (fuzz_urdf found it within
/// seconds: tests/bad_inputs/fuzz/urdf_joint_child_of_itself.urdf), and a loop urdfdom then refuses for another
/// reason leaks inside it (its links own their children). So the tree is checked on the joints as written,
/// before urdfdom reads them: each link the child of one joint, no link its own ancestor. Each link is walked
/// once: a walk stops at a link known to reach the root.
void refuse_no_tree(const UrdfLines& lines, const std::string& path) {
  std::map<std::string, const std::pair<const std::string, UrdfJointLines>*> parent_joint;  // by child link
  for (const auto& joint : lines.joints) {
    const auto [at, fresh] = parent_joint.emplace(joint.second.child, &joint);
    if (!fresh && !joint.second.child.empty()) {
      // Named in the order written.
      const auto* first = at->second->second.joint < joint.second.joint ? at->second : &joint;
      const auto* second = first == &joint ? at->second : &joint;
      throw InputError({path, second->second.joint}, "link '" + joint.second.child + "' is the child of joints '" +
                                                         first->first + "' and '" + second->first +
                                                         "' (a link has one parent joint)");
    }
  }
  std::set<std::string> rooted;
  for (const auto& [name, link] : lines.links) {
    std::set<std::string> on_walk;
    std::vector<std::string> walk;
    for (std::string l = name; !rooted.count(l);) {
      const auto up = parent_joint.find(l);
      if (up == parent_joint.end()) break;
      if (!on_walk.insert(l).second)  // the joint into l closes the loop
        throw InputError({path, up->second->second.joint}, "joint '" + up->second->first + "': link '" + l +
                                                               "' is its own ancestor (a URDF's joints form a tree)");
      walk.push_back(l);
      l = up->second->second.parent;
    }
    rooted.insert(walk.begin(), walk.end());
  }
}

}  // namespace

void refuse_as_written(const UrdfLines& lines, const std::string& path) {
  if (!lines.xacro.empty())
    throw InputError({path, lines.xacro_line},
                     "a xacro file (" + lines.xacro + "), not a URDF yet: expand it first (xacro " +
                         std::filesystem::path(path).filename().string() + " > robot.urdf, ROS's xacro package)");
  if (lines.links.size() > ontology::limits::urdf_links)
    throw InputError({path, lines.robot}, "a robot description of " + std::to_string(lines.links.size()) + " links; " +
                                              ontology::limits::limit_text(ontology::limits::urdf_links));
  std::size_t shapes = 0;
  for (const auto& [name, link] : lines.links) shapes += link.collisions.size();
  if (shapes > ontology::limits::urdf_collision_shapes)
    throw InputError({path, lines.robot}, "a robot description of " + std::to_string(shapes) + " collision shapes; " +
                                              ontology::limits::limit_text(ontology::limits::urdf_collision_shapes));
  refuse_no_tree(lines, path);
}

}  // namespace ezs::planner
