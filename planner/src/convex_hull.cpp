#include "ezskiros/planner/convex_hull.hpp"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <cstdio>
#include <map>
#include <memory>
#include <stdexcept>

namespace ezs::planner {

TriangleMesh convex_hull(const TriangleMesh& mesh) {
  const int points = static_cast<int>(mesh.vertices.size() / 3);
  if (points < 4) throw std::runtime_error("a convex hull needs at least 4 vertices");
  std::vector<coordT> coords(mesh.vertices.begin(), mesh.vertices.end());  // Qhull may not write to ours
  // Qhull writes its messages to a stream: /dev/null, and the error is ours to say.
  const std::unique_ptr<FILE, int (*)(FILE*)> quiet(std::fopen("/dev/null", "w"), &std::fclose);
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, quiet.get());
  // Qt: triangulated facets; the hull's vertices only (interior points are dropped).
  char options[] = "qhull Qt";
  const int status = qh_new_qhull(qh, 3, points, coords.data(), False, options, quiet.get(), quiet.get());
  TriangleMesh hull;
  if (status == 0) {
    std::map<int, std::uint32_t> index;  // Qhull's point id -> hull vertex
    auto vertex_of = [&](vertexT* v) {
      const int id = qh_pointid(qh, v->point);
      auto [it, fresh] = index.emplace(id, static_cast<std::uint32_t>(hull.vertices.size() / 3));
      if (fresh)
        for (int k = 0; k < 3; ++k) hull.vertices.push_back(mesh.vertices[static_cast<std::size_t>(3 * id + k)]);
      return it->second;
    };
    facetT* facet = nullptr;
    FORALLfacets {
      std::vector<std::uint32_t> tri;
      vertexT* vertex = nullptr;
      vertexT** vertexp = nullptr;
      FOREACHvertex_(facet->vertices) tri.push_back(vertex_of(vertex));
      if (tri.size() != 3) continue;  // Qt triangulates every facet
      // Wind it so that its normal is Qhull's outward facet normal.
      auto at = [&](std::uint32_t i) {
        return Eigen::Vector3d(hull.vertices[3 * i], hull.vertices[3 * i + 1], hull.vertices[3 * i + 2]);
      };
      const Eigen::Vector3d n = (at(tri[1]) - at(tri[0])).cross(at(tri[2]) - at(tri[0]));
      if (n.dot(Eigen::Vector3d(facet->normal[0], facet->normal[1], facet->normal[2])) < 0) std::swap(tri[1], tri[2]);
      hull.triangles.insert(hull.triangles.end(), tri.begin(), tri.end());
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  if (status != 0 || hull.triangles.empty())
    throw std::runtime_error("the mesh's vertices span no volume (Qhull status " + std::to_string(status) + ")");
  hull.min = hull.max = Eigen::Vector3d(hull.vertices[0], hull.vertices[1], hull.vertices[2]);
  for (std::size_t i = 0; i < hull.vertices.size(); i += 3) {
    const Eigen::Vector3d p(hull.vertices[i], hull.vertices[i + 1], hull.vertices[i + 2]);
    hull.min = hull.min.cwiseMin(p);
    hull.max = hull.max.cwiseMax(p);
  }
  return hull;
}

}  // namespace ezs::planner
