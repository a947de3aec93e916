#include "ezskiros/library/record_scene.hpp"

#include <cmath>

namespace ezs::library {

namespace {
// Multiplying by a power of ten and dividing back gives the double nearest the decimal, which prints short.
double round_to(double v, double scale) {
  return std::round(v * scale) / scale + 0.0;
}
}  // namespace

nlohmann::ordered_json pose_json(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d p = pose.translation();
  Eigen::Quaterniond q(pose.linear());
  q.normalize();
  return {round_to(p.x(), 1e4), round_to(p.y(), 1e4), round_to(p.z(), 1e4), round_to(q.x(), 1e5),
          round_to(q.y(), 1e5), round_to(q.z(), 1e5), round_to(q.w(), 1e5)};
}

nlohmann::ordered_json shape_json(const planner::Shape& shape) {
  nlohmann::ordered_json j;
  switch (shape.kind) {
    case planner::Shape::Kind::box:
      j["type"] = "box";
      j["size"] = {shape.size.x(), shape.size.y(), shape.size.z()};
      break;
    case planner::Shape::Kind::cylinder:
      j["type"] = "cylinder";  // along the shape's z axis (URDF and ODE convention)
      j["radius"] = shape.size.x();
      j["length"] = shape.size.y();
      break;
    case planner::Shape::Kind::sphere:
      j["type"] = "sphere";
      j["radius"] = shape.size.x();
      break;
    case planner::Shape::Kind::mesh:
    case planner::Shape::Kind::convex: {
      // The page draws a collision mesh as its bounding box (docs/record-format.md).
      j["type"] = "box";
      j["size"] = {shape.size.x(), shape.size.y(), shape.size.z()};
      j["pose"] = pose_json(shape.origin * Eigen::Translation3d((shape.mesh->min + shape.mesh->max) / 2));
      return j;
    }
  }
  j["pose"] = pose_json(shape.origin);
  return j;
}

nlohmann::ordered_json scene_json(const planner::ArmModel& arm, const sim::SceneSpec& scene,
                                  std::vector<std::size_t>& recorded_links) {
  nlohmann::ordered_json j;
  j["links"] = nlohmann::ordered_json::array();
  recorded_links.clear();
  for (std::size_t l = 0; l < arm.links().size(); ++l) {
    const planner::Link& link = arm.links()[l];
    if (link.shapes.empty()) continue;
    nlohmann::ordered_json shapes = nlohmann::ordered_json::array();
    for (const auto& s : link.shapes) shapes.push_back(shape_json(s));
    j["links"].push_back({{"name", link.name}, {"finger", link.finger >= 0}, {"shapes", shapes}});
    recorded_links.push_back(l);
  }
  j["objects"] = nlohmann::ordered_json::array();
  for (const auto& o : scene.objects)
    j["objects"].push_back({{"id", o.id},
                            {"label", o.label.empty() ? o.id : o.label},
                            {"dynamic", o.mass > 0},
                            {"shape", shape_json(o.shape)}});
  j["joints"] = nlohmann::ordered_json::array();
  for (const auto& lim : arm.limits())
    j["joints"].push_back({{"name", lim.name}, {"lower", lim.lower}, {"upper", lim.upper}});
  return j;
}

}  // namespace ezs::library
