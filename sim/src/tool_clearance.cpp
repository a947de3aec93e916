#include "ezskiros/sim/tool_clearance.hpp"

#include <limits>
#include <utility>

namespace ezs::sim {

namespace {
/// The links the chain's last joint carries: that joint's link and every link below it. Their frames relative
/// to the tcp depend on the fingers only.
std::vector<bool> carried_by_last_joint(const planner::ArmModel& arm) {
  const auto& links = arm.links();
  std::vector<bool> carried(links.size(), false);
  for (std::size_t l = 0; l < links.size(); ++l) {  // parents come before their children
    const bool last_joint = links[l].arm_joint == arm.dof() - 1;
    carried[l] = last_joint || (links[l].parent >= 0 && carried[static_cast<std::size_t>(links[l].parent)]);
  }
  return carried;
}
}  // namespace

ToolClearance::ToolClearance(const planner::ArmModel& arm, const SceneSpec& scene) : arm_(arm) {
  ensure_ode();
  objects_ = dHashSpaceCreate(nullptr);
  for (std::size_t o = 0; o < scene.objects.size(); ++o) make_object_geom(objects_, scene, o, meshes_, owners_);
  const std::vector<bool> carried = carried_by_last_joint(arm);
  for (std::size_t l = 0; l < arm.links().size(); ++l) {
    if (!carried[l]) continue;
    for (const planner::Shape& shape : arm.links()[l].shapes) {
      tool_geoms_.push_back(make_geom(nullptr, shape, meshes_));
      tool_shapes_.push_back(shape);
      tool_links_.push_back(static_cast<int>(l));
    }
  }
}

ToolClearance::~ToolClearance() {
  for (dGeomID g : tool_geoms_) dGeomDestroy(g);
  dSpaceDestroy(objects_);
}

std::string ToolClearance::touches(const Eigen::Isometry3d& tcp, double opening,
                                   const std::function<bool(std::size_t)>& among) const {
  // Any joint values do: the carried links' frames relative to the tcp are the same for all of them.
  const auto frames = arm_.link_frames(arm_.zero(), opening);
  const Eigen::Isometry3d to_world = tcp * frames[static_cast<std::size_t>(arm_.tip_link())].inverse();
  struct Search {
    const std::function<bool(std::size_t)>* among;
    int object = std::numeric_limits<int>::max();
  };
  std::pair<int, std::size_t> first{std::numeric_limits<int>::max(), 0};  // object, tool geom
  for (std::size_t i = 0; i < tool_geoms_.size(); ++i) {
    place_geom(tool_geoms_[i], to_world * frames[static_cast<std::size_t>(tool_links_[i])] * tool_shapes_[i].origin);
    Search search{&among};
    dSpaceCollide2(tool_geoms_[i], reinterpret_cast<dGeomID>(objects_), &search, [](void* data, dGeomID a, dGeomID b) {
      auto* s = static_cast<Search*>(data);
      const auto* owner = static_cast<const GeomOwner*>(dGeomGetData(dGeomGetData(a) != nullptr ? a : b));
      if (owner->object >= s->object || !(*s->among)(static_cast<std::size_t>(owner->object))) return;
      dContactGeom contact;
      if (dCollide(a, b, 1, &contact, sizeof(dContactGeom)) > 0) s->object = owner->object;
    });
    if (search.object < first.first) first = {search.object, i};
  }
  if (first.first == std::numeric_limits<int>::max()) return {};
  return arm_.links()[static_cast<std::size_t>(tool_links_[first.second])].name + " touches " +
         owners_[static_cast<std::size_t>(first.first)].name;
}

}  // namespace ezs::sim
