// The demo arm's URDF (sim/data/ezs_ur5.urdf) edited one way for a test, and the error a URDF is refused with.
#pragma once

#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../temp_file.hpp"
#include "ezskiros/planner/arm_model.hpp"

namespace ezs_test {

inline std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// `text` with its first `from` replaced by `to` (a test whose edit finds nothing fails).
inline void replace(std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
}

/// Adds `elements` (joints and links) to the demo arm's URDF, before its tcp joint.
inline void add_before_tcp_joint(std::string& urdf, const std::string& elements) {
  const std::string tcp = R"(<joint name="tcp_joint")";
  replace(urdf, tcp, elements + tcp);
}

/// A cable guide on the demo arm's forearm, a 6 cm box about the point of the wrist_1 axis where wrist_2_link is
/// mounted: wrist_2_link's cylinder, 2.5 cm off that axis, is inside it whatever the joints (a contact by design,
/// which only an SRDF's disable_collisions allows). The elements add_before_tcp_joint adds.
inline const std::string kCableGuide =
    R"(<joint name="cable_guide_joint" type="fixed"><parent link="forearm_link"/><child link="cable_guide"/>)"
    R"(<origin xyz="0 0.093 0.39225"/></joint>)"
    "\n"
    R"(<link name="cable_guide"><collision><geometry><box size="0.06 0.06 0.06"/></geometry></collision></link>)"
    "\n";

/// The demo arm's URDF edited by `edit`, in a temporary file of its own (NAME.urdf).
struct EditedArm : TempFile {
  template <class Edit>
  EditedArm(const std::string& name, Edit edit) : TempFile(name + ".urdf", edited(edit)) {}

 private:
  template <class Edit>
  static std::string edited(Edit& edit) {
    std::string urdf = text_of(EZS_ARM_URDF);
    edit(urdf);
    return urdf;
  }
};

/// What ArmModel::from_urdf refuses `path` with; empty when it reads it.
inline std::string load_error(const std::string& path, const std::vector<std::string>& package_paths = {}) {
  try {
    (void)ezs::planner::ArmModel::from_urdf(path, "", package_paths);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace ezs_test
