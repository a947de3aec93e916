#include "ezskiros/library/recorder.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "ezskiros/library/record_scene.hpp"
#include "ezskiros/ontology/atomic_file.hpp"
#include "ezskiros/ontology/diagnostics.hpp"

namespace ezs::library {

namespace {
double round_mm(double v) {
  return std::round(v * 1e4) / 1e4 + 0.0;
}
double round_time(double t) {
  return std::round(t * 1e4) / 1e4 + 0.0;
}
std::string stamp(double t) {
  char b[32];
  std::snprintf(b, sizeof b, "[%7.2fs] ", t);
  return b;
}
}  // namespace

void Recorder::on_tree(const std::vector<runtime::TreeEntry>& nodes) {
  tree_ = nodes;
  tree_paths_.clear();
  for (const auto& n : nodes) tree_paths_.insert(n.path);
}
void Recorder::on_subtree(const std::vector<runtime::TreeEntry>& nodes) {
  // Built again each time its compound starts, with the same paths: the record lists each node once.
  for (const auto& n : nodes)
    if (tree_paths_.insert(n.path).second) tree_.push_back(n);
}
void Recorder::on_state(double time, const std::string& path, runtime::Status s, const std::string& detail) {
  events_.push_back({time, path, runtime::to_string(s), detail});
  if (s == runtime::Status::running) last_started_ = path;  // a plan is made by the node that just started
  if (!quiet_ && progress_ != nullptr)                      // line by line: a pipe or a log sees progress as it happens
    *progress_ << stamp(time)
               << ontology::one_line(path + ": " + runtime::to_string(s) + (detail.empty() ? "" : " (" + detail + ")"))
               << std::endl;
}
void Recorder::on_world_change(double time, const std::string& what) {
  changes_.push_back({time, what});
  if (!quiet_ && progress_ != nullptr) *progress_ << stamp(time) << "world: " << ontology::one_line(what) << std::endl;
}
void Recorder::on_message(double time, const std::string& path, const std::string& text) {
  messages_.emplace_back(time, path + ": " + text);
  if (!quiet_ && progress_ != nullptr) *progress_ << stamp(time) << ontology::one_line(path + ": " + text) << std::endl;
}
void Recorder::describe(const planner::ArmModel& arm, const sim::SceneSpec& scene) {
  arm_ = &arm;
  scene_ = scene_json(arm, scene, recorded_links_);
}
void Recorder::set_report(const runtime::Report& report) {
  report_ = nlohmann::ordered_json::parse(runtime::format_json(report));
}
void Recorder::on_plan(double time, const planner::PlanResult& r) {
  Plan p{time, last_started_, r.planning_seconds * 1000, r.trajectory.duration(), {}, {}};
  for (const auto& q : r.path) p.waypoints.emplace_back(q.data(), q.data() + q.size());
  // The tcp every ~2 degrees of the largest joint step: what the planner's collision checks sweep, drawn.
  for (std::size_t i = 0; arm_ != nullptr && i < r.path.size(); ++i) {
    if (i == 0) {
      p.tcp_path.push_back(arm_->fk(r.path[0]).translation());
      continue;
    }
    const planner::Joints step = r.path[i] - r.path[i - 1];
    const int n = std::max(1, static_cast<int>(std::ceil(step.cwiseAbs().maxCoeff() / 0.035)));
    for (int k = 1; k <= n; ++k) p.tcp_path.push_back(arm_->fk(r.path[i - 1] + step * (double(k) / n)).translation());
  }
  plans_.push_back(std::move(p));
}
void Recorder::sample(const sim::SimWorld& sim) {
  Sample s;
  s.t = sim.time();
  const auto q = sim.joints();
  s.joints.assign(q.data(), q.data() + q.size());
  s.gripper = sim.gripper_opening();
  for (const auto& id : sim.object_ids()) s.objects.emplace_back(id, sim.object_pose(id));
  s.held = sim.held().value_or("");
  for (const std::size_t l : recorded_links_)
    s.links.push_back(sim.link_pose(l).value_or(Eigen::Isometry3d::Identity()));
  samples_.push_back(std::move(s));
}

std::string Recorder::json(std::uint64_t seed, const std::string& outcome) const {
  nlohmann::ordered_json j;
  j["format"] = "ezskiros-record/2";
  j["seed"] = seed;
  j["outcome"] = outcome;
  j["report"] = report_;
  j["scene"] = scene_;
  j["tree"] = nlohmann::ordered_json::array();
  for (const auto& n : tree_) {
    nlohmann::ordered_json node = {{"node", n.path}, {"parent", n.parent}, {"kind", n.kind}};
    if (!n.skill.empty()) node["skill"] = n.skill;
    j["tree"].push_back(std::move(node));
  }
  j["events"] = nlohmann::ordered_json::array();
  for (const auto& e : events_)
    j["events"].push_back({{"t", round_time(e.t)}, {"node", e.path}, {"state", e.state}, {"detail", e.detail}});
  j["messages"] = nlohmann::ordered_json::array();
  for (const auto& [t, m] : messages_) j["messages"].push_back({{"t", round_time(t)}, {"text", m}});
  j["trajectories"] = nlohmann::ordered_json::array();
  for (const auto& p : plans_) {
    nlohmann::ordered_json tcp = nlohmann::ordered_json::array();
    for (const auto& x : p.tcp_path) tcp.push_back({round_mm(x.x()), round_mm(x.y()), round_mm(x.z())});
    j["trajectories"].push_back({{"t", round_time(p.t)},
                                 {"node", p.node},
                                 {"planning_ms", p.planning_ms},
                                 {"duration", p.duration},
                                 {"waypoints", p.waypoints},
                                 {"tcp_path", tcp}});
  }
  j["world_changes"] = nlohmann::ordered_json::array();
  for (const auto& c : changes_) j["world_changes"].push_back({{"t", round_time(c.t)}, {"change", c.what}});
  j["samples"] = nlohmann::ordered_json::array();
  for (const auto& s : samples_) {
    nlohmann::ordered_json objects = nlohmann::ordered_json::object();
    for (const auto& [id, pose] : s.objects) objects[id] = pose_json(pose);
    nlohmann::ordered_json links = nlohmann::ordered_json::array();
    for (const auto& pose : s.links) links.push_back(pose_json(pose));
    j["samples"].push_back({{"t", round_time(s.t)},
                            {"joints", s.joints},
                            {"gripper", s.gripper},
                            {"held", s.held},
                            {"objects", objects},
                            {"links", links}});
  }
  return j.dump(1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

void Recorder::save(const std::string& path, std::uint64_t seed, const std::string& outcome) const {
  ontology::write_atomically(path, json(seed, outcome), "the record");
}

}  // namespace ezs::library
