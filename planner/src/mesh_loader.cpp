#include "ezskiros/planner/mesh_loader.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <filesystem>
#include <stdexcept>

namespace ezs::planner {

namespace {
/// The formats a URDF's collision meshes come in. Assimp's other importers (forty-odd formats, some rarely
/// exercised) never see a file: Assimp reads a file with the importer of its extension (it guesses by content
/// only for an extension no importer claims), so a mesh is read by one of these or refused.
constexpr const char* kMeshFormats[] = {"stl", "dae", "obj"};

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty()) ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

TriangleMesh load_mesh(const std::string& path, const Eigen::Vector3d& scale) {
  std::error_code ec;
  if (const auto bytes = std::filesystem::file_size(path, ec); !ec && bytes > kMaxMeshBytes)
    throw std::runtime_error(path + ": " + std::to_string(bytes >> 20) + " MiB; a collision mesh file has at most " +
                             std::to_string(kMaxMeshBytes >> 20) + " MiB");
  const std::string ext = lower_extension(path);
  if (std::find_if(std::begin(kMeshFormats), std::end(kMeshFormats), [&](const char* f) { return ext == f; }) ==
      std::end(kMeshFormats))
    throw std::runtime_error(path + ": a collision mesh is an STL, COLLADA (.dae) or OBJ file");
  Assimp::Importer importer;
  // Points and lines are no collision geometry; node transforms are baked in, so the meshes are in the file's frame.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // A COLLADA file's <up_axis>Z_UP</up_axis> is ROS's convention (z up, as rviz and MoveIt read it); Assimp would
  // turn the model to y up (a quarter turn about x) unless told not to.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                     aiProcess_SortByPType | aiProcess_PreTransformVertices);
  if (scene == nullptr) throw std::runtime_error(path + ": cannot read the mesh: " + importer.GetErrorString());
  TriangleMesh m;
  std::size_t triangles = 0;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) triangles += scene->mMeshes[i]->mNumFaces;
  if (triangles > kMaxMeshTriangles)
    throw std::runtime_error(path + ": " + std::to_string(triangles) + " triangles; a collision mesh has at most " +
                             std::to_string(kMaxMeshTriangles));
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* mesh = scene->mMeshes[i];
    const auto base = static_cast<std::uint32_t>(m.vertices.size() / 3);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      const Eigen::Vector3d q(p.x * scale.x(), p.y * scale.y(), p.z * scale.z());
      if (!q.allFinite())  // ODE and Qhull would compute with it
        throw std::runtime_error(path + ": vertex " + std::to_string(v) + " of mesh " + std::to_string(i) +
                                 " is not a finite point");
      m.vertices.insert(m.vertices.end(), {q.x(), q.y(), q.z()});
      m.min = m.vertices.size() == 3 ? q : m.min.cwiseMin(q);
      m.max = m.vertices.size() == 3 ? q : m.max.cwiseMax(q);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (unsigned k = 0; k < 3; ++k) m.triangles.push_back(base + face.mIndices[k]);
    }
  }
  if (m.triangles.empty()) throw std::runtime_error(path + ": the mesh has no triangles");
  return m;
}

}  // namespace ezs::planner
