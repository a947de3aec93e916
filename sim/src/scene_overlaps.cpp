#include "ezskiros/sim/scene_overlaps.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>

#include "ezskiros/sim/ode_geometry.hpp"

namespace ezs::sim {

namespace {
/// `point` (in the world) lies inside `shape` by more than `margin`.
bool inside(const planner::Shape& shape, const Eigen::Vector3d& point, double margin) {
  const Eigen::Vector3d p = shape.origin.inverse() * point;
  switch (shape.kind) {
    case planner::Shape::Kind::box:
      return (p.cwiseAbs().array() < shape.size.array() / 2 - margin).all();
    case planner::Shape::Kind::cylinder:  // radius, length; its axis is z, as ODE's
      return p.head<2>().norm() < shape.size.x() - margin && std::abs(p.z()) < shape.size.y() / 2 - margin;
    case planner::Shape::Kind::sphere:
      return p.norm() < shape.size.x() - margin;
    case planner::Shape::Kind::mesh:  // the scene's shapes are primitives
    case planner::Shape::Kind::convex:
      return false;
  }
  return false;
}

void keep_first(std::vector<Overlap>& found, std::size_t most) {
  std::sort(found.begin(), found.end(),
            [](const Overlap& x, const Overlap& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  if (found.size() > most) found.resize(most);
}
}  // namespace

Overlaps overlaps(const SceneSpec& scene, double tolerance, std::size_t most) {
  ensure_ode();
  MeshData meshes;  // outlives the space, as ODE needs
  dSpaceID space = dHashSpaceCreate(nullptr);
  std::deque<GeomOwner> owners;
  for (std::size_t o = 0; o < scene.objects.size(); ++o) make_object_geom(space, scene, o, meshes, owners);
  struct Search {
    const SceneSpec* scene;
    double tolerance;
    std::size_t most;
    Overlaps found;
  } search{&scene, tolerance, most, {}};
  dSpaceCollide(space, &search, [](void* data, dGeomID ga, dGeomID gb) {
    auto* s = static_cast<Search*>(data);
    const auto a = static_cast<std::size_t>(static_cast<const GeomOwner*>(dGeomGetData(ga))->object);
    const auto b = static_cast<std::size_t>(static_cast<const GeomOwner*>(dGeomGetData(gb))->object);
    if (s->scene->objects[a].mass <= 0 && s->scene->objects[b].mass <= 0) return;
    std::array<dContactGeom, 8> contacts{};
    const int n = dCollide(ga, gb, static_cast<int>(contacts.size()), contacts.data(), sizeof(dContactGeom));
    double depth = 0;
    for (int i = 0; i < n; ++i)
      depth = std::max(depth, static_cast<double>(contacts[static_cast<std::size_t>(i)].depth));
    const auto& objects = s->scene->objects;
    long centre_of = -1;
    if (inside(objects[b].shape, objects[a].shape.origin.translation(), s->tolerance)) centre_of = static_cast<long>(a);
    if (inside(objects[a].shape, objects[b].shape.origin.translation(), s->tolerance)) centre_of = static_cast<long>(b);
    if (depth <= s->tolerance && centre_of < 0) return;
    ++s->found.total;
    s->found.first.push_back({std::min(a, b), std::max(a, b), depth, centre_of});
    if (s->found.first.size() >= 2 * s->most + 1) keep_first(s->found.first, s->most);  // memory bounded by most
  });
  dSpaceDestroy(space);
  keep_first(search.found.first, most);
  return search.found;
}

}  // namespace ezs::sim
