// What the end-to-end tests of a run share: a session's options for a scene and a task, and how far an object
// ended from where the task put it.
#pragma once

#include <string>

#include "ezskiros/library/run_session.hpp"

namespace ezs_e2e {

inline const std::string S = "http://rvmi.aau.dk/ontologies/skiros.owl#";

inline ezs::library::RunOptions task(const std::string& scene, const std::string& task_file, std::uint64_t seed) {
  ezs::library::RunOptions o;
  o.default_ontology = EZS_PROJECT_ONTOLOGY;
  o.launch.scene = scene;
  o.launch.task = task_file;
  o.seed = seed;
  o.quiet = true;
  return o;
}

/// Where the simulation has `object`, against where `spot` is in the world model (a cup's centre is 5 cm above).
inline double miss(const ezs::library::RunOutcome& r, const std::string& object, const std::string& spot) {
  const ezs::runtime::WorldModel& world = *r.loaded->scene;
  const Eigen::Vector3d target =
      ezs::library::element_frame(world, ezs::runtime::FrameIndex(world), S + spot).translation() +
      Eigen::Vector3d(0, 0, 0.05);
  return (r.environment->sim().object_pose(S + object).translation() - target).norm();
}

}  // namespace ezs_e2e
