#include "ezskiros/sim/sim_world.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <numbers>

namespace ezs::sim {

namespace {
void set_body_pose(dBodyID b, const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d p = pose.translation();
  dBodySetPosition(b, p.x(), p.y(), p.z());
  const Eigen::Matrix3d r = pose.linear();
  dMatrix3 m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m[i * 4 + j] = r(i, j);
    m[i * 4 + 3] = 0;
  }
  dBodySetRotation(b, m);
}
Eigen::Isometry3d body_pose(dBodyID b) {
  const dReal* p = dBodyGetPosition(b);
  const dReal* r = dBodyGetRotation(b);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t.linear()(i, j) = r[i * 4 + j];
  return t;
}
void set_mass(dBodyID b, const planner::Shape& shape, double mass) {
  dMass m;
  switch (shape.kind) {
    case planner::Shape::Kind::box:
      dMassSetBoxTotal(&m, mass, shape.size.x(), shape.size.y(), shape.size.z());
      break;
    case planner::Shape::Kind::cylinder:
      dMassSetCylinderTotal(&m, mass, 3, shape.size.x(), shape.size.y());
      break;
    case planner::Shape::Kind::sphere:
      dMassSetSphereTotal(&m, mass, shape.size.x());
      break;
    case planner::Shape::Kind::mesh:  // its bounding box: a link's own inertia comes from the URDF
    case planner::Shape::Kind::convex:
      dMassSetBoxTotal(&m, mass, shape.size.x(), shape.size.y(), shape.size.z());
      break;
  }
  dBodySetMass(b, &m);
}
}  // namespace

SimWorld::SimWorld(const planner::ArmModel& arm, const SceneSpec& scene, const planner::Joints& q0, SimOptions options)
    : arm_(arm), options_(options), hold_q_(q0) {
  ensure_ode();
  world_ = dWorldCreate();
  dWorldSetGravity(world_, 0, 0, options_.gravity);
  dWorldSetERP(world_, 0.2);
  dWorldSetCFM(world_, 1e-6);
  space_ = dSimpleSpaceCreate(nullptr);
  contacts_ = dJointGroupCreate(0);
  // The floor, a table's height below the table top: what falls off the table lands somewhere.
  floor_owner_ = {GeomOwner::Kind::object, -1, -1, "floor"};
  dGeomSetData(dCreatePlane(space_, 0, 0, 1, options_.floor_height), &floor_owner_);

  // The arm: a body per link that has mass, placed at q0 (the body origin is the link frame).
  const double opening = arm.finger_travel();
  const auto frames = arm.link_frames(q0, opening);
  link_body_.assign(arm.links().size(), nullptr);
  for (std::size_t l = 0; l < arm.links().size(); ++l) {
    const planner::Link& link = arm.links()[l];
    // A frame (no mass, no shapes) needs no body, unless a joint moves it: a hinge or a slider joins two bodies
    // (a massless link between two revolute joints had none, and reading its joint made ODE abort).
    if (link.mass <= 0 && link.shapes.empty() && link.arm_joint < 0 && link.finger < 0) continue;
    dBodyID b = dBodyCreate(world_);
    dMass m;
    // A URDF may give a link no mass or a zero inertia (UR5's ee_link, a massless link between two joints): ODE
    // needs a positive definite one, so such a link gets that of a small solid.
    const double mass = std::max(link.mass, 0.01);
    const Eigen::Matrix3d inertia =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(link.inertia).eigenvalues().minCoeff() > 1e-9
            ? link.inertia
            : Eigen::Matrix3d(Eigen::Matrix3d::Identity() * mass * 1e-4);
    dMassSetParameters(&m, mass, 0, 0, 0, inertia(0, 0), inertia(1, 1), inertia(2, 2), inertia(0, 1), inertia(0, 2),
                       inertia(1, 2));
    dBodySetMass(b, &m);
    set_body_pose(b, frames[l]);
    link_body_[l] = b;
    for (const auto& shape : link.shapes) {
      dGeomID g = make_geom(space_, shape, meshes_);
      dGeomSetBody(g, b);
      const Eigen::Vector3d p = shape.origin.translation();
      dGeomSetOffsetPosition(g, p.x(), p.y(), p.z());
      const Eigen::Matrix3d r = shape.origin.linear();
      dMatrix3 rm;
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) rm[i * 4 + j] = r(i, j);
        rm[i * 4 + 3] = 0;
      }
      dGeomSetOffsetRotation(g, rm);
      owners_.push_back({GeomOwner::Kind::arm, static_cast<int>(l), -1, link.name});
      dGeomSetData(g, &owners_.back());
    }
  }
  arm_joints_.assign(static_cast<std::size_t>(arm.dof()), nullptr);
  joint_offset_.assign(static_cast<std::size_t>(arm.dof()), 0.0);
  hinge_last_.assign(static_cast<std::size_t>(arm.dof()), 0.0);
  hinge_turns_.assign(static_cast<std::size_t>(arm.dof()), 0);
  for (std::size_t l = 0; l < arm.links().size(); ++l) {
    const planner::Link& link = arm.links()[l];
    if (link_body_[l] == nullptr) continue;
    // The nearest ancestor that is a body: a frame without mass or shapes (a UR5's tool0) has none.
    dBodyID parent = nullptr;
    for (int p = link.parent; p >= 0 && parent == nullptr; p = arm.links()[static_cast<std::size_t>(p)].parent)
      parent = link_body_[static_cast<std::size_t>(p)];
    const Eigen::Vector3d anchor = frames[l].translation();
    const Eigen::Vector3d axis = frames[l].linear() * link.axis;
    dJointID j;
    if (link.parent < 0) {
      j = dJointCreateFixed(world_, nullptr);  // the base, bolted to the world
      dJointAttach(j, link_body_[l], nullptr);
      dJointSetFixed(j);
      continue;
    }
    if (link.arm_joint >= 0 && link.prismatic) {
      j = dJointCreateSlider(world_, nullptr);  // a linear axis: ODE measures its travel from where it was made
      dJointAttach(j, link_body_[l], parent);
      dJointSetSliderAxis(j, axis.x(), axis.y(), axis.z());
      arm_joints_[static_cast<std::size_t>(link.arm_joint)] = j;
      joint_offset_[static_cast<std::size_t>(link.arm_joint)] = q0[link.arm_joint];
      dJointSetSliderParam(j, dParamFMax, arm.limits()[static_cast<std::size_t>(link.arm_joint)].effort * 2.0);
    } else if (link.arm_joint >= 0) {
      j = dJointCreateHinge(world_, nullptr);
      dJointAttach(j, link_body_[l], parent);
      dJointSetHingeAnchor(j, anchor.x(), anchor.y(), anchor.z());
      dJointSetHingeAxis(j, axis.x(), axis.y(), axis.z());
      arm_joints_[static_cast<std::size_t>(link.arm_joint)] = j;
      joint_offset_[static_cast<std::size_t>(link.arm_joint)] = q0[link.arm_joint];
      dJointSetHingeParam(j, dParamFMax, arm.limits()[static_cast<std::size_t>(link.arm_joint)].effort * 2.0);
    } else if (link.finger >= 0) {
      j = dJointCreateSlider(world_, nullptr);
      dJointAttach(j, link_body_[l], parent);
      dJointSetSliderAxis(j, axis.x(), axis.y(), axis.z());
      dJointSetSliderParam(j, dParamFMax, arm.finger_limits()[static_cast<std::size_t>(link.finger)].effort);
      dJointSetSliderParam(j, dParamLoStop, -opening);
      dJointSetSliderParam(j, dParamHiStop, 0.0);
      finger_joints_.push_back(j);
    } else {
      j = dJointCreateFixed(world_, nullptr);
      dJointAttach(j, link_body_[l], parent);
      dJointSetFixed(j);
    }
  }
  // The scene.
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const ObjectSpec& spec = scene.objects[o];
    dGeomID g = make_geom(space_, spec.shape, meshes_);
    dBodyID b = nullptr;
    if (spec.mass > 0) {
      b = dBodyCreate(world_);
      set_mass(b, spec.shape, spec.mass);
      set_body_pose(b, spec.shape.origin);
      dGeomSetBody(g, b);
    } else {
      place_geom(g, spec.shape.origin);
    }
    owners_.push_back({GeomOwner::Kind::object, -1, static_cast<int>(o), spec.id});
    dGeomSetData(g, &owners_.back());
    object_body_.push_back(b);
    object_geom_.push_back(g);
    object_id_.push_back(spec.id);
  }
}

SimWorld::~SimWorld() {
  dJointGroupDestroy(contacts_);
  dSpaceDestroy(space_);
  dWorldDestroy(world_);
}

void SimWorld::follow(const planner::Trajectory& t) {
  trajectory_ = t;
  trajectory_start_ = time_;
  if (!t.empty()) hold_q_ = t.waypoints().back();
}

bool SimWorld::moving() const {
  const bool arm = !trajectory_.empty() && time_ - trajectory_start_ < trajectory_.duration() + 0.3;
  return arm || std::abs(gripper_opening() - finger_target_) > 0.002;
}

void SimWorld::set_gripper(double opening) {
  finger_target_ = std::clamp(opening, 0.0, arm_.finger_travel());
  close_requested_ = finger_target_ < arm_.finger_travel() / 2;
  if (!close_requested_) grip_lost_ = false;
}

double SimWorld::gripper_opening() const {
  if (finger_joints_.empty()) return 0;
  // The slider is 0 at creation (open), negative when closing.
  return arm_.finger_travel() + dJointGetSliderPosition(finger_joints_[0]);
}

planner::Joints SimWorld::joints() const {
  planner::Joints q(arm_.dof());
  for (int i = 0; i < arm_.dof(); ++i) {
    dJointID j = arm_joints_[static_cast<std::size_t>(i)];
    const auto k = static_cast<std::size_t>(i);
    const double travel = dJointGetType(j) == dJointTypeSlider
                              ? dJointGetSliderPosition(j)
                              : dJointGetHingeAngle(j) + 2 * std::numbers::pi * hinge_turns_[k];
    q[i] = joint_offset_[k] + travel;
  }
  return q;
}

Eigen::Isometry3d SimWorld::tcp_pose() const {
  return arm_.fk(joints());
}

std::optional<Eigen::Isometry3d> SimWorld::link_pose(std::size_t link) const {
  if (link >= link_body_.size() || link_body_[link] == nullptr) return std::nullopt;
  return body_pose(link_body_[link]);
}

Eigen::Isometry3d SimWorld::object_pose(const std::string& id) const {
  for (std::size_t o = 0; o < object_id_.size(); ++o) {
    if (object_id_[o] != id) continue;
    if (object_body_[o] != nullptr) return body_pose(object_body_[o]);
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    const dReal* p = dGeomGetPosition(object_geom_[o]);
    const dReal* r = dGeomGetRotation(object_geom_[o]);
    t.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) t.linear()(i, j) = r[i * 4 + j];
    return t;
  }
  return Eigen::Isometry3d::Identity();
}

std::optional<std::string> SimWorld::held() const {
  if (grasped_ < 0) return std::nullopt;
  return object_id_[static_cast<std::size_t>(grasped_)];
}

std::vector<std::string> SimWorld::object_ids() const {
  return object_id_;
}

void SimWorld::knock_out(const Eigen::Vector3d& impulse) {
  if (grasped_ < 0) return;
  dBodyID b = object_body_[static_cast<std::size_t>(grasped_)];
  dJointDestroy(grasp_);
  grasp_ = nullptr;
  grasped_ = -1;
  grip_lost_ = true;  // still told to close, but it slipped: no re-grasp until the gripper opens again
  dMass mass;
  dBodyGetMass(b, &mass);
  // Out of the fingers' reach first (a knock, not a push the fingers would still pinch against).
  if (impulse.norm() > 0) {
    const dReal* p = dBodyGetPosition(b);
    const Eigen::Vector3d out = impulse.normalized() * 0.08;
    dBodySetPosition(b, p[0] + out.x(), p[1] + out.y(), p[2] + out.z());
  }
  const dReal* v = dBodyGetLinearVel(b);
  dBodySetLinearVel(b, v[0] + impulse.x() / mass.mass, v[1] + impulse.y() / mass.mass, v[2] + impulse.z() / mass.mass);
}

void SimWorld::drive() {
  // Arm: the trajectory's velocity plus a correction of the position error, within 1.5x the joint limit.
  const planner::TrajectoryPoint target =
      trajectory_.empty() ? planner::TrajectoryPoint{hold_q_, arm_.zero()} : trajectory_.at(time_ - trajectory_start_);
  const planner::Joints q = joints();
  for (int i = 0; i < arm_.dof(); ++i) {
    const double vmax = arm_.limits()[static_cast<std::size_t>(i)].velocity * 1.5;
    const double v = std::clamp(target.qd[i] + options_.position_gain * (target.q[i] - q[i]), -vmax, vmax);
    dJointID j = arm_joints_[static_cast<std::size_t>(i)];
    if (dJointGetType(j) == dJointTypeSlider)
      dJointSetSliderParam(j, dParamVel, v);
    else
      dJointSetHingeParam(j, dParamVel, v);
  }
  // Fingers: each slider measures how far it has closed from open (0 open, minus the travel closed, in its own axis).
  // Each at most as fast as its joint's velocity limit (the sliders were made in the order of the fingers).
  for (std::size_t i = 0; i < finger_joints_.size(); ++i) {
    const double opening = arm_.finger_travel() + dJointGetSliderPosition(finger_joints_[i]);
    const double speed = arm_.finger_limits()[i].velocity;
    dJointSetSliderParam(finger_joints_[i], dParamVel, std::clamp(10.0 * (finger_target_ - opening), -speed, speed));
  }
}

void SimWorld::collide() {
  finger_touches_.clear();
  dSpaceCollide(space_, this, [](void* data, dGeomID a, dGeomID b) {
    auto* self = static_cast<SimWorld*>(data);
    const auto* oa = static_cast<const GeomOwner*>(dGeomGetData(a));
    const auto* ob = static_cast<const GeomOwner*>(dGeomGetData(b));
    const bool arm_a = oa->kind == GeomOwner::Kind::arm, arm_b = ob->kind == GeomOwner::Kind::arm;
    if (arm_a && arm_b) return;  // the motors keep the arm from folding into itself; the planner avoids it
    dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
    if (ba == nullptr && bb == nullptr) return;
    if (ba != nullptr && bb != nullptr && dAreConnectedExcluding(ba, bb, dJointTypeContact)) return;
    dContact contact[8];
    const int n = dCollide(a, b, 8, &contact[0].geom, sizeof(dContact));
    if (n == 0) return;
    // Which finger touches which object, for grasping.
    for (const auto& [arm, obj] : {std::pair{oa, ob}, std::pair{ob, oa}}) {
      if (arm->kind != GeomOwner::Kind::arm || obj->kind != GeomOwner::Kind::object) continue;
      const int finger = self->arm_.links()[static_cast<std::size_t>(arm->link)].finger;
      if (finger >= 0 && obj->object >= 0) self->finger_touches_[obj->object] |= 1 << finger;
    }
    for (int i = 0; i < n; ++i) {
      contact[i].surface.mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
      contact[i].surface.mu = self->options_.friction;
      contact[i].surface.soft_erp = 0.2;
      contact[i].surface.soft_cfm = 1e-5;
      dJointID c = dJointCreateContact(self->world_, self->contacts_, &contact[i]);
      dJointAttach(c, ba, bb);
    }
  });
}

void SimWorld::update_grasp() {
  const bool closing = close_requested_;
  if (grasped_ >= 0 && !closing) {
    dJointDestroy(grasp_);
    grasp_ = nullptr;
    grasped_ = -1;
  }
  if (grasped_ < 0 && closing && !grip_lost_) {
    // Held once every finger touches it (two for a parallel gripper; a mask of 3 took a three-finger one never).
    const int all_fingers = (1 << finger_joints_.size()) - 1;
    for (const auto& [object, mask] : finger_touches_) {
      if (mask != all_fingers || object_body_[static_cast<std::size_t>(object)] == nullptr) continue;
      const int tool = arm_.links()[static_cast<std::size_t>(arm_.tip_link())].parent;
      grasp_ = dJointCreateFixed(world_, nullptr);
      dJointAttach(grasp_, object_body_[static_cast<std::size_t>(object)], link_body_[static_cast<std::size_t>(tool)]);
      dJointSetFixed(grasp_);
      grasped_ = object;
      finger_target_ = std::max(finger_target_, gripper_opening());  // hold where the fingers stopped
      break;
    }
  }
}

void SimWorld::step() {
  drive();
  collide();
  update_grasp();
  dWorldStep(world_, options_.dt);
  dJointGroupEmpty(contacts_);
  count_turns();
  time_ += options_.dt;
}

void SimWorld::count_turns() {
  // A step turns a joint by far less than pi (at most its velocity limit times dt): a jump of more than pi is the
  // wrap.
  for (std::size_t k = 0; k < arm_joints_.size(); ++k) {
    if (dJointGetType(arm_joints_[k]) == dJointTypeSlider) continue;
    const double angle = dJointGetHingeAngle(arm_joints_[k]);
    if (angle - hinge_last_[k] > std::numbers::pi) --hinge_turns_[k];
    if (angle - hinge_last_[k] < -std::numbers::pi) ++hinge_turns_[k];
    hinge_last_[k] = angle;
  }
}

void SimWorld::run_for(double seconds) {
  const double end = time_ + seconds;
  while (time_ < end - 1e-12) step();
}

void SimWorld::run_until_idle(double max_seconds) {
  const double end = time_ + max_seconds;
  while (moving() && time_ < end) step();
}

}  // namespace ezs::sim
