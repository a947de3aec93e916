#include "ezskiros/library/sim_environment.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace ezs::library {

namespace {
const std::string S = "http://rvmi.aau.dk/ontologies/skiros.owl#";
const std::string R = "http://www.inf.ufrgs.br/phi-group/ontologies/RParts.owl#";

std::optional<double> number(const runtime::WorldModel& w, const runtime::Element& e, const std::string& local) {
  const auto v = w.values(e, S + local);
  if (v.empty()) return std::nullopt;
  char* end = nullptr;
  const double d = std::strtod(v.front()->value.lexical.c_str(), &end);
  if (end == v.front()->value.lexical.c_str()) return std::nullopt;
  return d;
}
std::string text(const runtime::WorldModel& w, const runtime::Element& e, const std::string& local) {
  const auto v = w.values(e, S + local);
  return v.empty() ? std::string() : v.front()->value.lexical;
}
Eigen::Isometry3d down() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  return t;
}
}  // namespace

namespace {
/// The element's own pose, in its base frame; `oriented` says whether it gives an orientation.
Eigen::Isometry3d local_pose(const runtime::WorldModel& w, const runtime::Element& e, bool& oriented) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(number(w, e, "PositionX").value_or(0), number(w, e, "PositionY").value_or(0),
                                    number(w, e, "PositionZ").value_or(0));
  oriented = false;
  if (const auto qw = number(w, e, "OrientationW")) {
    Eigen::Quaterniond q(*qw, number(w, e, "OrientationX").value_or(0), number(w, e, "OrientationY").value_or(0),
                         number(w, e, "OrientationZ").value_or(0));
    if (q.norm() > 1e-6) {
      t.linear() = q.normalized().toRotationMatrix();
      oriented = true;
    }
  }
  return t;
}
constexpr double kMoved = 0.005;  // metres: an object farther than this from its world-model pose has moved
}  // namespace

Eigen::Isometry3d element_frame(const runtime::WorldModel& w, const runtime::FrameIndex& frames,
                                const std::string& id) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  bool oriented = false;
  const runtime::Element* e = w.find(id);
  for (int depth = 0; e != nullptr && depth < runtime::FrameIndex::max_depth; ++depth) {
    t = local_pose(w, *e, oriented) * t;
    e = frames.parent(w, *e);
  }
  return t;
}

Eigen::Isometry3d element_pose(const runtime::WorldModel& w, const runtime::FrameIndex& frames, const std::string& id) {
  Eigen::Isometry3d t = element_frame(w, frames, id);
  bool oriented = false;
  if (const runtime::Element* e = w.find(id)) local_pose(w, *e, oriented);
  if (!oriented) t.linear() = down().linear();
  return t;
}

Eigen::Isometry3d element_pose(const runtime::WorldModel& w, const std::string& id) {
  return element_pose(w, runtime::FrameIndex(w), id);
}

sim::SceneSpec scene_from_world(const runtime::WorldModel& w) {
  sim::SceneSpec scene;
  const runtime::FrameIndex frames(w);
  for (const auto& [id, e] : w.elements()) {
    const std::string shape = text(w, e, "Shape");
    if (shape.empty()) continue;
    planner::Shape s;
    const double x = number(w, e, "SizeX").value_or(0.05), y = number(w, e, "SizeY").value_or(0.05),
                 z = number(w, e, "SizeZ").value_or(0.05);
    if (shape == "cylinder") {
      s.kind = planner::Shape::Kind::cylinder;
      s.size = {x / 2, z, 0};
    } else if (shape == "sphere") {
      s.kind = planner::Shape::Kind::sphere;
      s.size = {x / 2, 0, 0};
    } else {
      s.kind = planner::Shape::Kind::box;
      s.size = {x, y, z};
    }
    s.origin = Eigen::Isometry3d::Identity();
    s.origin.translation() = element_frame(w, frames, id).translation();
    const bool movable = w.is_a(e, S + "Manipulatable");
    scene.objects.push_back({id, s, movable ? number(w, e, "Weight").value_or(0.2) : 0.0, w.curie(id)});
  }
  return scene;
}

planner::Joints start_configuration(const planner::ArmModel& arm, const runtime::WorldModel& world,
                                    const std::string& arm_id, std::uint64_t seed) {
  // Solved for from a home configuration: for a 6-joint arm the demo arm's (elbow up, tool down), for another
  // every joint in the middle of its range.
  planner::Joints home = arm.zero();
  if (arm.dof() == 6) home << 0.0, -1.2, 1.6, -1.97, -1.57, 0.0;
  for (int i = 0; i < arm.dof() && arm.dof() != 6; ++i)
    home[i] = (arm.limits()[static_cast<std::size_t>(i)].lower + arm.limits()[static_cast<std::size_t>(i)].upper) / 2;
  const auto at = world.objects(arm_id, S + "at");
  if (!at.empty()) {
    std::mt19937_64 rng(seed);
    if (auto ik = arm.ik(element_pose(world, at.front()), home, rng, 40); ik.q) return *ik.q;
  }
  return home;
}

SimEnvironment::SimEnvironment(sim::SceneSpec shapes, const planner::Joints& start, std::uint64_t seed,
                               planner::ArmModel arm)
    : arm_(std::move(arm)), scene_(std::move(shapes)), seed_(seed) {
  sim_ = std::make_unique<sim::SimWorld>(arm_, scene_, start);
  checker_ = std::make_unique<sim::OdeCollisionChecker>(arm_, scene_);
  planner_ = std::make_unique<planner::MotionPlanner>(arm_, *checker_);
}

void SimEnvironment::advance() {
  const int steps = static_cast<int>(std::lround(kTick / sim::SimOptions{}.dt));
  for (int i = 0; i < steps; ++i) {
    if (disturbance_ && sim_->time() >= disturbance_->at && sim_->held()) {
      sim_->knock_out(disturbance_->impulse);
      disturbance_.reset();
    }
    sim_->step();
  }
  if (after_tick) after_tick(*sim_);
}

planner::PlanResult SimEnvironment::plan_to(const Eigen::Isometry3d& target) {
  // The checker sees the objects where the simulation has them, and the held one travelling with the tcp.
  for (const auto& o : scene_.objects)
    if (o.mass > 0) checker_->update_object(o.id, sim_->object_pose(o.id));
  const auto held = sim_->held();
  checker_->hold(held, held ? sim_->tcp_pose().inverse() * sim_->object_pose(*held) : Eigen::Isometry3d::Identity());
  checker_->set_finger_opening(sim_->gripper_opening());
  planner::PlanOptions o;
  o.seed = seed_ + static_cast<std::uint64_t>(plans_++);
  planner::PlanResult r = planner_->plan_to_pose(sim_->joints(), target, o);
  if (after_plan) after_plan(sim_->time(), r);
  return r;
}

std::string SimEnvironment::support_of(const runtime::WorldModel& world, const std::string& object) const {
  const Eigen::Vector3d p = sim_->object_pose(object).translation();
  // The nearest location under it (a table spot), else a workstation whose top it lies on, else the scene.
  const runtime::FrameIndex frames(world);
  std::string best;
  double best_d = 0.08;
  for (const runtime::Element* l : world.of_class(S + "Location")) {
    if (world.is_a(*l, S + "TransformationPose") || world.is_a(*l, S + "Workstation")) continue;
    const Eigen::Vector3d lp = element_frame(world, frames, l->id).translation();
    const double d = std::hypot(lp.x() - p.x(), lp.y() - p.y());
    if (d < best_d && std::abs(lp.z() - p.z()) < 0.15) {
      best_d = d;
      best = l->id;
    }
  }
  if (!best.empty()) return best;
  for (const runtime::Element* l : world.of_class(S + "Workstation")) {
    const Eigen::Vector3d c = element_frame(world, frames, l->id).translation();
    const double hx = number(world, *l, "SizeX").value_or(0) / 2, hy = number(world, *l, "SizeY").value_or(0) / 2;
    if (std::abs(p.x() - c.x()) <= hx && std::abs(p.y() - c.y()) <= hy && p.z() > c.z() && p.z() < c.z() + 0.3)
      return l->id;
  }
  const auto scenes = world.of_class(S + "Scene");
  return scenes.empty() ? std::string() : scenes.front()->id;
}

void SimEnvironment::relocate(runtime::WorldModel& world, runtime::ExecutionObserver& observer,
                              const std::string& object, const char* why) {
  const std::string support = support_of(world, object);
  for (const auto& c : world.subjects(S + "contain", object)) {
    if (c == support) continue;
    if (world.unrelate(c, S + "contain", object))
      observer.on_world_change(time(),
                               "- " + world.curie(c) + " skiros:contain " + world.curie(object) + " (" + why + ")");
  }
  if (!support.empty() && world.relate(support, S + "contain", object))
    observer.on_world_change(time(),
                             "+ " + world.curie(support) + " skiros:contain " + world.curie(object) + " (" + why + ")");
}

void SimEnvironment::perceive(runtime::WorldModel& world, runtime::ExecutionObserver& observer) {
  // Only what the skills did not cause: an object that left a gripper still told to hold it.
  const auto held = sim_->held();
  if (last_held_ && !held && sim_->closing() && world.find(*last_held_) != nullptr)
    relocate(world, observer, *last_held_, "perceived: dropped");
  last_held_ = held;
  // Where loose objects came to rest: one that has not moved since the last tick but lies away from where the
  // world model has it (placed, dropped, pushed) is written back in its base frame, so that what is attached to
  // it (its grasp and approach poses, given in its frame) moves with it.
  std::optional<runtime::FrameIndex> frames;
  for (const auto& o : scene_.objects) {
    if (o.mass <= 0 || (held && *held == o.id) || world.find(o.id) == nullptr) continue;
    const Eigen::Isometry3d now = sim_->object_pose(o.id);
    const auto last = last_position_.find(o.id);
    const bool resting = last != last_position_.end() && (now.translation() - last->second).norm() < 1e-4;
    last_position_[o.id] = now.translation();
    if (!resting) continue;
    if (!frames) frames.emplace(world);
    if ((element_frame(world, *frames, o.id).translation() - now.translation()).norm() < kMoved) continue;
    record_pose(world, *frames, observer, o.id, now);
  }
}

void SimEnvironment::record_pose(runtime::WorldModel& world, const runtime::FrameIndex& frames,
                                 runtime::ExecutionObserver& observer, const std::string& object,
                                 const Eigen::Isometry3d& pose) {
  // The index of perceive(): writing poses adds no frame names.
  const runtime::Element* e = world.find(object);
  const runtime::BaseFrame f = frames.base_frame(*e);
  const Eigen::Isometry3d base = f.kind == runtime::BaseFrame::Kind::element ? element_frame(world, frames, f.element)
                                                                             : Eigen::Isometry3d::Identity();
  const Eigen::Isometry3d local = base.inverse() * pose;
  const Eigen::Quaterniond q(local.linear());
  const std::pair<const char*, double> values[] = {{"PositionX", local.translation().x()},
                                                   {"PositionY", local.translation().y()},
                                                   {"PositionZ", local.translation().z()},
                                                   {"OrientationX", q.x()},
                                                   {"OrientationY", q.y()},
                                                   {"OrientationZ", q.z()},
                                                   {"OrientationW", q.w()}};
  for (const auto& [name, v] : values) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", v);
    world.set_value(object, S + name, {text, "http://www.w3.org/2001/XMLSchema#float"});
  }
  char where[96];
  std::snprintf(where, sizeof where, "(%.3f, %.3f, %.3f)", pose.translation().x(), pose.translation().y(),
                pose.translation().z());
  observer.on_world_change(time(), "= " + world.curie(object) + " at " + where + " (perceived at rest)");
}

void SimEnvironment::settle(runtime::WorldModel& world, runtime::ExecutionObserver& observer, double seconds) {
  // After a failure: let what fell come to rest, then say where it lies.
  sim_->run_for(seconds);
  const auto held = sim_->held();
  for (const auto& o : scene_.objects) {
    if (o.mass <= 0 || (held && *held == o.id) || world.find(o.id) == nullptr) continue;
    relocate(world, observer, o.id, "perceived at rest");
  }
}

}  // namespace ezs::library
