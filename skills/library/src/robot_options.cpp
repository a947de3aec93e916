#include "ezskiros/library/robot_options.hpp"

#include <filesystem>
#include <stdexcept>

#include "ezskiros/planner/urdf_resources.hpp"

namespace ezs::library {

namespace {
const std::string kRobotPart = "http://www.inf.ufrgs.br/phi-group/ontologies/cora.owl#robotPart";

/// A scene's string as it is shown in a message: quoted, its control characters escaped (a value cannot forge
/// lines of the output).
std::string shown(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      static const char* hex = "0123456789abcdef";
      out += std::string("\\x") + hex[(c >> 4) & 0xf] + hex[c & 0xf];
      continue;
    }
    out += c;
  }
  return out + "\"";
}

const runtime::DataValue* first_value(const runtime::WorldModel& w, const runtime::Element& e,
                                      const std::string& property) {
  const auto values = w.values(e, property);
  return values.empty() ? nullptr : values.front();
}
}  // namespace

std::vector<std::string> package_search_path(const RobotOptions& robot) {
  std::vector<std::string> paths = robot.package_paths;
  for (auto& p : planner::ros_package_path()) paths.push_back(std::move(p));
  return paths;
}

RobotOptions with_scene_robot(RobotOptions given, const runtime::WorldModel& scene, const std::string& scene_file) {
  if (!given.urdf.empty()) return given;
  const auto arms = scene.of_class(kArmDevice);
  if (arms.empty()) return given;
  // The arm device first, then the robot it is a part of.
  std::vector<const runtime::Element*> candidates{arms.front()};
  for (const auto& robot : scene.objects(arms.front()->id, kRobotPart))
    if (const runtime::Element* r = scene.find(robot)) candidates.push_back(r);
  for (const runtime::Element* e : candidates) {
    const runtime::DataValue* urdf = first_value(scene, *e, kRobotDescription);
    if (urdf == nullptr) continue;
    const std::string dir = std::filesystem::path(scene_file).parent_path().string();
    const auto found =
        planner::resolve_resource(urdf->value.lexical, dir.empty() ? "." : dir, package_search_path(given));
    if (!found || !std::filesystem::is_regular_file(*found))
      throw std::runtime_error(scene_file + ":" + std::to_string(urdf->line) + ": " + scene.curie(e->id) +
                               "'s skiros:RobotDescription " + shown(urdf->value.lexical) +
                               ": no such file (a path relative to the scene file, file:// or package:// on the "
                               "package path: --package-path DIR, ROS_PACKAGE_PATH)");
    given.urdf = *found;
    if (given.tip.empty())
      if (const runtime::DataValue* tip = first_value(scene, *e, kTipLink)) given.tip = tip->value.lexical;
    return given;
  }
  return given;
}

}  // namespace ezs::library
