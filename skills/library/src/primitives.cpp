// The primitives of the library that act in the simulation, written as users write theirs
// (ezs::runtime::PrimitiveOf<S>): move_arm plans and executes, the gripper opens and closes; with the world-model
// utilities (world_model_primitives.cpp), they are what primitives() gives the executor. Parameters are read through
// the descriptions' members, ontology terms through ezs::iri_v.
#include <cstdio>

#include <ezskiros/library/primitives.hpp>
#include <ezskiros/library/world_model_primitives.hpp>

#include "ezskiros/library/sim_environment.hpp"

namespace ezs::library {

namespace {

using runtime::PrimitiveContext;
using runtime::PrimitiveOf;
using runtime::Status;

const std::string kAt(ezs::iri_v<skiros::at>), kContainerState(ezs::iri_v<skiros::ContainerState>);
const std::string kXsdString = "http://www.w3.org/2001/XMLSchema#string";

SimEnvironment& env(PrimitiveContext& c) {
  return dynamic_cast<SimEnvironment&>(c.environment);
}

class MoveArmImpl : public PrimitiveOf<MoveArm> {
 public:
  Status on_start(PrimitiveContext& c) override {
    target_ = element_pose(c.world, c[skill.Target]);
    const planner::PlanResult r = env(c).plan_to(target_);
    if (!r.ok) {
      failure = "cannot plan to " + c.world.curie(c[skill.Target]) + ": " + r.reason;
      return Status::failure;
    }
    char msg[160];
    std::snprintf(msg, sizeof msg, "planned to %s in %.1f ms: %zu waypoints, %.2f s",
                  c.world.curie(c[skill.Target]).c_str(), r.planning_seconds * 1000, r.path.size(),
                  r.trajectory.duration());
    c.observer.on_message(c.environment.time(), c.path, msg);
    env(c).sim().follow(r.trajectory);
    return Status::running;
  }
  Status execute(PrimitiveContext& c) override {
    if (env(c).sim().moving()) return Status::running;
    const double off = (env(c).sim().tcp_pose().translation() - target_.translation()).norm();
    if (off > 0.01) {
      char msg[120];
      std::snprintf(msg, sizeof msg, "the arm stopped %.1f cm from the target", off * 100);
      failure = msg;
      return Status::failure;
    }
    for (const auto& old : c.world.objects(c[skill.Arm], kAt)) c.unrelate(c[skill.Arm], kAt, old);
    c.relate(c[skill.Arm], kAt, c[skill.Target]);
    return Status::success;
  }
  void on_preempt(PrimitiveContext& c) override {
    const planner::Joints q = env(c).sim().joints();
    env(c).sim().follow(planner::Trajectory({q, q}, env(c).arm().limits()));  // stop where it is
  }

 private:
  Eigen::Isometry3d target_;
};

class GripperOpenImpl : public PrimitiveOf<GripperOpen> {
 public:
  Status on_start(PrimitiveContext& c) override {
    env(c).sim().set_gripper(env(c).arm().finger_travel());
    return Status::running;
  }
  Status execute(PrimitiveContext& c) override {
    if (env(c).sim().moving()) return Status::running;
    c.set_value(c[skill.Gripper], kContainerState, {"Empty", kXsdString});
    return Status::success;
  }
};

class GripperCloseImpl : public PrimitiveOf<GripperClose> {
 public:
  Status on_start(PrimitiveContext& c) override {
    env(c).sim().set_gripper(0.0);
    return Status::running;
  }
  Status execute(PrimitiveContext& c) override {
    if (env(c).sim().moving() && !env(c).sim().held()) return Status::running;
    const auto held = env(c).sim().held();
    if (!held || *held != c[skill.Object]) {
      failure = "the gripper closed without holding " + c.world.curie(c[skill.Object]);
      return Status::failure;
    }
    c.set_value(c[skill.Gripper], kContainerState, {"Full", kXsdString});
    return Status::success;
  }
};

}  // namespace

std::map<std::string, runtime::PrimitiveFactory> primitives() {
  std::map<std::string, runtime::PrimitiveFactory> all = world_model_primitives();
  all.insert({runtime::implementation_of<MoveArmImpl>(), runtime::implementation_of<GripperOpenImpl>(),
              runtime::implementation_of<GripperCloseImpl>()});
  return all;
}

}  // namespace ezs::library
