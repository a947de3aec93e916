#include "ezskiros/sim/ode_collision_checker.hpp"

namespace ezs::sim {

OdeCollisionChecker::OdeCollisionChecker(const planner::ArmModel& arm, const SceneSpec& scene)
    : arm_(arm), scene_(scene), finger_(arm.finger_travel()) {
  ensure_ode();
  space_ = dSimpleSpaceCreate(nullptr);  // simple space: a deterministic pair order
  // Links no joint moves relative to the world: the base and what is bolted to it.
  for (const auto& l : arm.links())
    fixed_to_world_.push_back(l.arm_joint < 0 && l.finger < 0 &&
                              (l.parent < 0 || fixed_to_world_[static_cast<std::size_t>(l.parent)]));
  for (std::size_t l = 0; l < arm.links().size(); ++l)
    for (const auto& shape : arm.links()[l].shapes) {
      dGeomID g = make_geom(space_, shape, meshes_);
      owners_.push_back({GeomOwner::Kind::arm, static_cast<int>(l), -1, arm.links()[l].name});
      dGeomSetData(g, &owners_.back());
      arm_geoms_.emplace_back(g, shape);
      arm_geom_link_.push_back(static_cast<int>(l));
    }
  for (std::size_t o = 0; o < scene_.objects.size(); ++o)
    object_geoms_.push_back(make_object_geom(space_, scene_, o, meshes_, owners_));
}

OdeCollisionChecker::~OdeCollisionChecker() {
  dSpaceDestroy(space_);
}

void OdeCollisionChecker::update_object(const std::string& id, const Eigen::Isometry3d& pose, bool present) {
  for (std::size_t o = 0; o < scene_.objects.size(); ++o) {
    if (scene_.objects[o].id != id) continue;
    scene_.objects[o].shape.origin = pose;
    place_geom(object_geoms_[o], pose);
    if (present)
      dGeomEnable(object_geoms_[o]);
    else
      dGeomDisable(object_geoms_[o]);
  }
}

namespace {
/// A held object is checked a little smaller than it is: it starts resting on its support, and touching that
/// support is not a collision the plan must avoid.
void resize(dGeomID g, const planner::Shape& s, double shrink) {
  switch (s.kind) {
    case planner::Shape::Kind::box:
      dGeomBoxSetLengths(g, s.size.x() - 2 * shrink, s.size.y() - 2 * shrink, s.size.z() - 2 * shrink);
      break;
    case planner::Shape::Kind::cylinder:
      dGeomCylinderSetParams(g, s.size.x() - shrink, s.size.y() - 2 * shrink);
      break;
    case planner::Shape::Kind::sphere:
      dGeomSphereSetRadius(g, s.size.x() - shrink);
      break;
    case planner::Shape::Kind::mesh:  // scene objects are primitive shapes; a mesh is checked as it is
    case planner::Shape::Kind::convex:
      break;
  }
}
constexpr double kHeldMargin = 0.004;
}  // namespace

void OdeCollisionChecker::hold(std::optional<std::string> id, const Eigen::Isometry3d& in_tcp) {
  if (held_ >= 0)
    resize(object_geoms_[static_cast<std::size_t>(held_)], scene_.objects[static_cast<std::size_t>(held_)].shape, 0);
  held_ = -1;
  held_in_tcp_ = in_tcp;
  if (!id) return;
  for (std::size_t o = 0; o < scene_.objects.size(); ++o)
    if (scene_.objects[o].id == *id) held_ = static_cast<int>(o);
  if (held_ >= 0)
    resize(object_geoms_[static_cast<std::size_t>(held_)], scene_.objects[static_cast<std::size_t>(held_)].shape,
           kHeldMargin);
}

void OdeCollisionChecker::place(const planner::Joints& q) const {
  const auto frames = arm_.link_frames(q, finger_);
  for (std::size_t i = 0; i < arm_geoms_.size(); ++i)
    place_geom(arm_geoms_[i].first, frames[static_cast<std::size_t>(arm_geom_link_[i])] * arm_geoms_[i].second.origin);
  if (held_ >= 0)
    place_geom(object_geoms_[static_cast<std::size_t>(held_)],
               frames[static_cast<std::size_t>(arm_.tip_link())] * held_in_tcp_);
}

std::pair<const GeomOwner*, const GeomOwner*> OdeCollisionChecker::first_contact(const planner::Joints& q) const {
  place(q);
  struct Search {
    const OdeCollisionChecker* self;
    std::pair<const GeomOwner*, const GeomOwner*> found{nullptr, nullptr};
  } search{this};
  dSpaceCollide(space_, &search, [](void* data, dGeomID a, dGeomID b) {
    auto* s = static_cast<Search*>(data);
    if (s->found.first != nullptr) return;
    const auto* oa = static_cast<const GeomOwner*>(dGeomGetData(a));
    const auto* ob = static_cast<const GeomOwner*>(dGeomGetData(b));
    const bool arm_a = oa->kind == GeomOwner::Kind::arm, arm_b = ob->kind == GeomOwner::Kind::arm;
    const int held = s->self->held_;
    const bool held_a = !arm_a && oa->object == held, held_b = !arm_b && ob->object == held;
    if (!arm_a && !arm_b && !held_a && !held_b) return;  // the world against itself
    if (arm_a && arm_b && s->self->arm_.self_collision_ignored(oa->link, ob->link)) return;
    // The held object against the gripper holding it.
    auto gripper = [&](const GeomOwner* o) {
      const auto& l = s->self->arm_.links()[static_cast<std::size_t>(o->link)];
      return o->kind == GeomOwner::Kind::arm &&
             (l.finger >= 0 ||
              o->link == s->self->arm_.links()[static_cast<std::size_t>(s->self->arm_.tip_link())].parent);
    };
    if ((held_a && arm_b && gripper(ob)) || (held_b && arm_a && gripper(oa))) return;
    // The arm's base against the static scene it is mounted on: no motion changes that contact (the UR5's base
    // mesh sits on the table top).
    auto mounted = [&](const GeomOwner* arm, const GeomOwner* other) {
      return arm->kind == GeomOwner::Kind::arm && other->kind == GeomOwner::Kind::object && other->object >= 0 &&
             s->self->scene_.objects[static_cast<std::size_t>(other->object)].mass <= 0 &&
             s->self->fixed_to_world_[static_cast<std::size_t>(arm->link)];
    };
    if (mounted(oa, ob) || mounted(ob, oa)) return;
    dContactGeom contact;
    if (dCollide(a, b, 1, &contact, sizeof(dContactGeom)) > 0) s->found = {oa, ob};
  });
  return search.found;
}

bool OdeCollisionChecker::in_collision(const planner::Joints& q) const {
  return first_contact(q).first != nullptr;
}

std::string OdeCollisionChecker::describe(const planner::Joints& q) const {
  const auto [a, b] = first_contact(q);
  if (a == nullptr) return {};
  return a->name + " touches " + b->name;
}

std::optional<std::pair<int, int>> OdeCollisionChecker::self_contact(const planner::Joints& q) const {
  const auto [a, b] = first_contact(q);
  if (a == nullptr || a->kind != GeomOwner::Kind::arm || b->kind != GeomOwner::Kind::arm) return std::nullopt;
  return std::pair{a->link, b->link};
}

}  // namespace ezs::sim
