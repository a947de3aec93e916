#include "ezskiros/library/sim_environment.hpp"

#include <cmath>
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

Eigen::Isometry3d element_pose(const runtime::WorldModel& w, const std::string& id) {
  Eigen::Isometry3d t = down();
  const runtime::Element* e = w.find(id);
  if (e == nullptr) return t;
  t.translation() = Eigen::Vector3d(number(w, *e, "PositionX").value_or(0), number(w, *e, "PositionY").value_or(0),
                                    number(w, *e, "PositionZ").value_or(0));
  const auto qw = number(w, *e, "OrientationW");
  if (qw) {
    Eigen::Quaterniond q(*qw, number(w, *e, "OrientationX").value_or(0), number(w, *e, "OrientationY").value_or(0),
                         number(w, *e, "OrientationZ").value_or(0));
    if (q.norm() > 1e-6) t.linear() = q.normalized().toRotationMatrix();
  }
  return t;
}

sim::SceneSpec scene_from_world(const runtime::WorldModel& w) {
  sim::SceneSpec scene;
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
    s.origin.translation() = element_pose(w, id).translation();
    const bool movable = w.is_a(e, S + "Manipulatable");
    scene.objects.push_back({id, s, movable ? number(w, e, "Weight").value_or(0.2) : 0.0, w.curie(id)});
  }
  return scene;
}

SimEnvironment::SimEnvironment(const runtime::WorldModel& world, const std::string& arm_id, std::uint64_t seed)
    : arm_(planner::ArmModel::from_urdf(EZS_ARM_URDF)), scene_(scene_from_world(world)), seed_(seed) {
  // The arm starts where the world model says it is (skiros:at a pose).
  planner::Joints home;
  home << 0.0, -1.2, 1.6, -1.97, -1.57, 0.0;
  planner::Joints q0 = home;
  const auto at = world.objects(arm_id, S + "at");
  if (!at.empty()) {
    std::mt19937_64 rng(seed);
    if (auto ik = arm_.ik(element_pose(world, at.front()), home, rng, 40); ik.q) q0 = *ik.q;
  }
  sim_ = std::make_unique<sim::SimWorld>(arm_, scene_, q0);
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
  std::string best;
  double best_d = 0.08;
  for (const runtime::Element* l : world.of_class(S + "Location")) {
    if (world.is_a(*l, S + "TransformationPose") || world.is_a(*l, S + "Workstation")) continue;
    const Eigen::Vector3d lp = element_pose(world, l->id).translation();
    const double d = std::hypot(lp.x() - p.x(), lp.y() - p.y());
    if (d < best_d && std::abs(lp.z() - p.z()) < 0.15) {
      best_d = d;
      best = l->id;
    }
  }
  if (!best.empty()) return best;
  for (const runtime::Element* l : world.of_class(S + "Workstation")) {
    const Eigen::Vector3d c = element_pose(world, l->id).translation();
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
