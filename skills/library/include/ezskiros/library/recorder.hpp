// The run as data (docs/record-format.md): the launch report, the arm's and the scene's shapes, tree events,
// planned trajectories, world-model changes, and the arm's joints, links and the objects' poses sampled over
// time. Also prints progress unless quiet.
#pragma once

#include <iosfwd>
#include <string>
#include <unordered_set>
#include <vector>

#include <nlohmann/json.hpp>

#include "ezskiros/planner/motion_planner.hpp"
#include "ezskiros/runtime/executor.hpp"
#include "ezskiros/runtime/report.hpp"
#include "ezskiros/sim/sim_world.hpp"

namespace ezs::library {

class Recorder : public runtime::ExecutionObserver {
 public:
  Recorder(std::ostream* progress, bool quiet) : progress_(progress), quiet_(quiet) {}

  void on_tree(const std::vector<runtime::TreeEntry>& nodes) override;
  void on_subtree(const std::vector<runtime::TreeEntry>& nodes) override;
  void on_state(double time, const std::string& path, runtime::Status s, const std::string& detail) override;
  void on_world_change(double time, const std::string& what) override;
  void on_message(double time, const std::string& path, const std::string& text) override;
  /// The shapes the simulation was built from; `arm` must outlive the recorder (plans' tcp paths use it).
  void describe(const planner::ArmModel& arm, const sim::SceneSpec& scene);
  /// The launch-time check report (recorded when it has problems, also when the run was refused).
  void set_report(const runtime::Report& report);
  void on_plan(double time, const planner::PlanResult& r);
  /// Joints, gripper and object poses at the simulation's current time.
  void sample(const sim::SimWorld& sim);

  [[nodiscard]] std::string json(std::uint64_t seed, const std::string& outcome) const;
  void save(const std::string& path, std::uint64_t seed, const std::string& outcome) const;

 private:
  struct Event {
    double t;
    std::string path, state, detail;
  };
  struct Change {
    double t;
    std::string what;
  };
  struct Plan {
    double t;
    std::string node;  // the move that planned it
    double planning_ms, duration;
    std::vector<std::vector<double>> waypoints;
    std::vector<Eigen::Vector3d> tcp_path;  // the tcp along the path (straight in joint space between waypoints)
  };
  struct Sample {
    double t;
    std::vector<double> joints;
    double gripper;
    std::vector<std::pair<std::string, Eigen::Isometry3d>> objects;  // every scene object's pose
    std::vector<Eigen::Isometry3d> links;                            // recorded_links_' poses
    std::string held;
  };
  std::ostream* progress_;
  bool quiet_;
  std::vector<runtime::TreeEntry> tree_;
  std::unordered_set<std::string> tree_paths_;  // tree_'s paths: a tree built at start is added once
  std::vector<Event> events_;
  std::vector<Change> changes_;
  std::vector<Plan> plans_;
  std::vector<Sample> samples_;
  std::vector<std::pair<double, std::string>> messages_;
  const planner::ArmModel* arm_ = nullptr;
  std::string last_started_;
  nlohmann::ordered_json scene_;
  nlohmann::ordered_json report_;
  std::vector<std::size_t> recorded_links_;
};

}  // namespace ezs::library
