// The static half of a run record: the arm's links and the scene's shapes as the simulation built them, so a
// viewer can draw the run without the URDF, the world model or the ontology (docs/record-format.md).
#pragma once

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "ezskiros/planner/arm_model.hpp"
#include "ezskiros/sim/scene_spec.hpp"

namespace ezs::library {

/// [x, y, z, qx, qy, qz, qw], rounded to 0.1 mm / 1e-5 (the record is read by people and by the viewer).
nlohmann::ordered_json pose_json(const Eigen::Isometry3d& pose);
/// The meshes a record's shapes draw, each written once however many shapes use it.
class RecordMeshes {
 public:
  /// The index of `mesh` in the record's "meshes" (added at its first use).
  std::size_t index(const planner::TriangleMesh& mesh);
  /// [{"vertices": [x, y, z, ...], "triangles": [i, j, k, ...]}, ...], vertices rounded to 10 um.
  [[nodiscard]] nlohmann::ordered_json json() const;

 private:
  std::vector<const planner::TriangleMesh*> meshes_;
};

/// {"type": "box", "size": [x, y, z]} | {"type": "cylinder", "radius", "length"} | {"type": "sphere", "radius"}
/// | {"type": "mesh", "mesh": index in "meshes"} (a collision mesh, or its convex hull), with "pose": the shape's
/// origin in its link (arm) or in the world (scene objects at the start).
nlohmann::ordered_json shape_json(const planner::Shape& shape, RecordMeshes& meshes);
/// {"links": [...], "objects": [...], "joints": [...], "meshes": [...]}; `recorded_links` receives the indices
/// of the links listed, in the order the samples' "links" arrays follow.
nlohmann::ordered_json scene_json(const planner::ArmModel& arm, const sim::SceneSpec& scene,
                                  std::vector<std::size_t>& recorded_links);

}  // namespace ezs::library
