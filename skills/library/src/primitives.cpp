// The primitives of the library: move_arm plans and executes, the gripper opens and closes in the simulation,
// the world-model utilities change the world model in one step.
#include <cstdio>

#include "ezskiros/library/sim_environment.hpp"

namespace ezs::library {

namespace {

const std::string S = "http://rvmi.aau.dk/ontologies/skiros.owl#";
using runtime::PrimitiveContext;
using runtime::Status;

SimEnvironment& env(PrimitiveContext& c) {
  return dynamic_cast<SimEnvironment&>(c.environment);
}

class MoveArm : public runtime::Primitive {
 public:
  Status on_start(PrimitiveContext& c) override {
    target_ = element_pose(c.world, c.param("Target"));
    const planner::PlanResult r = env(c).plan_to(target_);
    if (!r.ok) {
      failure = "cannot plan to " + c.world.curie(c.param("Target")) + ": " + r.reason;
      return Status::failure;
    }
    char msg[160];
    std::snprintf(msg, sizeof msg, "planned to %s in %.1f ms: %zu waypoints, %.2f s",
                  c.world.curie(c.param("Target")).c_str(), r.planning_seconds * 1000, r.path.size(),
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
    for (const auto& old : c.world.objects(c.param("Arm"), S + "at")) c.unrelate(c.param("Arm"), S + "at", old);
    c.relate(c.param("Arm"), S + "at", c.param("Target"));
    return Status::success;
  }
  void on_preempt(PrimitiveContext& c) override {
    const planner::Joints q = env(c).sim().joints();
    env(c).sim().follow(planner::Trajectory({q, q}, env(c).arm().limits()));  // stop where it is
  }

 private:
  Eigen::Isometry3d target_;
};

class GripperOpen : public runtime::Primitive {
 public:
  Status on_start(PrimitiveContext& c) override {
    env(c).sim().set_gripper(0.04);
    return Status::running;
  }
  Status execute(PrimitiveContext& c) override {
    if (env(c).sim().moving()) return Status::running;
    c.set_value(c.param("Gripper"), S + "ContainerState", {"Empty", "http://www.w3.org/2001/XMLSchema#string"});
    return Status::success;
  }
};

class GripperClose : public runtime::Primitive {
 public:
  Status on_start(PrimitiveContext& c) override {
    env(c).sim().set_gripper(0.0);
    return Status::running;
  }
  Status execute(PrimitiveContext& c) override {
    if (env(c).sim().moving() && !env(c).sim().held()) return Status::running;
    const auto held = env(c).sim().held();
    if (!held || *held != c.param("Object")) {
      failure = "the gripper closed without holding " + c.world.curie(c.param("Object"));
      return Status::failure;
    }
    c.set_value(c.param("Gripper"), S + "ContainerState", {"Full", "http://www.w3.org/2001/XMLSchema#string"});
    return Status::success;
  }
};

class WmMoveObject : public runtime::Primitive {
 public:
  Status execute(PrimitiveContext& c) override {
    c.unrelate(c.param("StartLocation"), S + "contain", c.param("Object"));
    c.relate(c.param("TargetLocation"), S + "contain", c.param("Object"));
    return Status::success;
  }
};

class WmSetRelation : public runtime::Primitive {
 public:
  Status execute(PrimitiveContext& c) override {
    const bool set = c.param("RelationState") != "false" && c.param("RelationState") != "0";
    if (set)
      c.relate(c.param("Src"), c.param("Relation"), c.param("Dst"));
    else
      c.unrelate(c.param("Src"), c.param("Relation"), c.param("Dst"));
    return Status::success;
  }
};

class WmSetProperties : public runtime::Primitive {
 public:
  Status execute(PrimitiveContext& c) override {
    c.set_value(c.param("Src"), c.param("Property"), {c.param("Value"), ""});
    return Status::success;
  }
};

template <class P>
runtime::PrimitiveFactory factory() {
  return [] { return std::make_unique<P>(); };
}

}  // namespace

std::map<std::string, runtime::PrimitiveFactory> primitives() {
  return {{"move_arm", factory<MoveArm>()},
          {"gripper_open", factory<GripperOpen>()},
          {"gripper_close", factory<GripperClose>()},
          {"wm_move_object", factory<WmMoveObject>()},
          {"wm_set_relation", factory<WmSetRelation>()},
          {"wm_set_properties", factory<WmSetProperties>()}};
}

}  // namespace ezs::library
