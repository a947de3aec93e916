#include "ezskiros/library/recorder.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <ostream>

#include "ezskiros/codegen/diagnostics.hpp"

namespace ezs::library {

namespace {
std::string stamp(double t) {
  char b[32];
  std::snprintf(b, sizeof b, "[%7.2fs] ", t);
  return b;
}
}  // namespace

void Recorder::on_state(double time, const std::string& path, runtime::Status s, const std::string& detail) {
  events_.push_back({time, path, runtime::to_string(s), detail});
  if (!quiet_ && progress_ != nullptr)
    *progress_ << stamp(time) << path << ": " << runtime::to_string(s) << (detail.empty() ? "" : " (" + detail + ")") << "\n";
}
void Recorder::on_world_change(double time, const std::string& what) {
  changes_.push_back({time, what});
  if (!quiet_ && progress_ != nullptr) *progress_ << stamp(time) << "world: " << what << "\n";
}
void Recorder::on_message(double time, const std::string& path, const std::string& text) {
  messages_.emplace_back(time, path + ": " + text);
  if (!quiet_ && progress_ != nullptr) *progress_ << stamp(time) << path << ": " << text << "\n";
}
void Recorder::on_plan(double time, const planner::PlanResult& r) {
  Plan p{time, r.planning_seconds * 1000, r.trajectory.duration(), {}};
  for (const auto& q : r.path) p.waypoints.push_back({q[0], q[1], q[2], q[3], q[4], q[5]});
  plans_.push_back(std::move(p));
}
void Recorder::sample(const sim::SimWorld& sim) {
  Sample s;
  s.t = sim.time();
  const auto q = sim.joints();
  s.joints = {q[0], q[1], q[2], q[3], q[4], q[5]};
  s.gripper = sim.gripper_opening();
  for (const auto& id : sim.object_ids()) {
    const Eigen::Isometry3d p = sim.object_pose(id);
    const Eigen::Quaterniond r(p.linear());
    s.objects.push_back({id, {p.translation().x(), p.translation().y(), p.translation().z(), r.x(), r.y(), r.z(), r.w()}});
  }
  s.held = sim.held().value_or("");
  samples_.push_back(std::move(s));
}

std::string Recorder::json(std::uint64_t seed, const std::string& outcome) const {
  nlohmann::ordered_json j;
  j["format"] = "ezskiros-record/1";
  j["seed"] = seed;
  j["outcome"] = outcome;
  j["events"] = nlohmann::ordered_json::array();
  for (const auto& e : events_) j["events"].push_back({{"t", e.t}, {"node", e.path}, {"state", e.state}, {"detail", e.detail}});
  j["messages"] = nlohmann::ordered_json::array();
  for (const auto& [t, m] : messages_) j["messages"].push_back({{"t", t}, {"text", m}});
  j["trajectories"] = nlohmann::ordered_json::array();
  for (const auto& p : plans_)
    j["trajectories"].push_back({{"t", p.t}, {"planning_ms", p.planning_ms}, {"duration", p.duration}, {"waypoints", p.waypoints}});
  j["world_changes"] = nlohmann::ordered_json::array();
  for (const auto& c : changes_) j["world_changes"].push_back({{"t", c.t}, {"change", c.what}});
  j["samples"] = nlohmann::ordered_json::array();
  for (const auto& s : samples_) {
    nlohmann::ordered_json objects = nlohmann::ordered_json::object();
    for (const auto& [id, pose] : s.objects) objects[id] = pose;
    j["samples"].push_back({{"t", s.t}, {"joints", s.joints}, {"gripper", s.gripper}, {"held", s.held}, {"objects", objects}});
  }
  return j.dump(1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

void Recorder::save(const std::string& path, std::uint64_t seed, const std::string& outcome) const {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << json(seed, outcome);
    if (!out) throw codegen::InputError({path, 0}, "cannot write the record");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw codegen::InputError({path, 0}, "cannot write the record");
}

}  // namespace ezs::library
