#include "ezskiros/library/record_scene.hpp"

#include <algorithm>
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

std::size_t RecordMeshes::index(const planner::TriangleMesh& mesh) {
  const auto at = std::find(meshes_.begin(), meshes_.end(), &mesh);
  if (at != meshes_.end()) return static_cast<std::size_t>(at - meshes_.begin());
  meshes_.push_back(&mesh);
  return meshes_.size() - 1;
}

nlohmann::ordered_json RecordMeshes::json() const {
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  for (const planner::TriangleMesh* m : meshes_) {
    nlohmann::ordered_json vertices = nlohmann::ordered_json::array();
    for (const double v : m->vertices) vertices.push_back(round_to(v, 1e5));
    all.push_back({{"vertices", std::move(vertices)}, {"triangles", m->triangles}});
  }
  return all;
}

nlohmann::ordered_json shape_json(const planner::Shape& shape, RecordMeshes& meshes) {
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
    case planner::Shape::Kind::convex:
      j["type"] = "mesh";  // what is collided: the triangle mesh, or its convex hull
      j["mesh"] = meshes.index(*shape.mesh);
      break;
  }
  j["pose"] = pose_json(shape.origin);
  return j;
}

nlohmann::ordered_json scene_json(const planner::ArmModel& arm, const sim::SceneSpec& scene,
                                  std::vector<std::size_t>& recorded_links) {
  nlohmann::ordered_json j;
  RecordMeshes meshes;
  j["links"] = nlohmann::ordered_json::array();
  recorded_links.clear();
  for (std::size_t l = 0; l < arm.links().size(); ++l) {
    const planner::Link& link = arm.links()[l];
    if (link.shapes.empty()) continue;
    nlohmann::ordered_json shapes = nlohmann::ordered_json::array();
    for (const auto& s : link.shapes) shapes.push_back(shape_json(s, meshes));
    j["links"].push_back({{"name", link.name}, {"finger", link.finger >= 0}, {"shapes", shapes}});
    recorded_links.push_back(l);
  }
  j["objects"] = nlohmann::ordered_json::array();
  for (const auto& o : scene.objects)
    j["objects"].push_back({{"id", o.id},
                            {"label", o.label.empty() ? o.id : o.label},
                            {"dynamic", o.mass > 0},
                            {"shape", shape_json(o.shape, meshes)}});
  j["joints"] = nlohmann::ordered_json::array();
  for (const auto& lim : arm.limits())
    j["joints"].push_back({{"name", lim.name}, {"lower", lim.lower}, {"upper", lim.upper}});
  j["meshes"] = meshes.json();
  return j;
}

}  // namespace ezs::library
