#include "ezskiros/planner/mesh_loader.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <new>

#if defined(__SANITIZE_ADDRESS__)
#define EZS_MESH_READER_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define EZS_MESH_READER_SANITIZED 1
#endif
#endif
#ifdef EZS_MESH_READER_SANITIZED
#include <sanitizer/common_interface_defs.h>
#endif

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

/// What Assimp reads from the file, checked: this runs in the child process of load_mesh.
TriangleMesh read_with_assimp(const std::string& path, const Eigen::Vector3d& scale) {
  Assimp::Importer importer;
  // Points and lines are no collision geometry; node transforms are baked in, so the meshes are in the file's frame.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // A COLLADA file's <up_axis>Z_UP</up_axis> is ROS's convention (z up, as rviz and MoveIt read it); Assimp would
  // turn the model to y up (a quarter turn about x) unless told not to.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                     aiProcess_SortByPType | aiProcess_PreTransformVertices);
  // Assimp catches what its importer throws and keeps only the text: std::bad_alloc's is the capped memory.
  if (scene == nullptr && std::strcmp(importer.GetErrorString(), std::bad_alloc().what()) == 0) throw std::bad_alloc();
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
      m.vertices.insert(m.vertices.end(), {q.x(), q.y(), q.z()});  // the bounding box: from_child, in the parent
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (unsigned k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= mesh->mNumVertices)  // ODE would read past the vertices
          throw std::runtime_error(path + ": triangle " + std::to_string(f) + " of mesh " + std::to_string(i) +
                                   " names vertex " + std::to_string(face.mIndices[k]) + " of " +
                                   std::to_string(mesh->mNumVertices));
        m.triangles.push_back(base + face.mIndices[k]);
      }
    }
  }
  if (m.triangles.empty()) throw std::runtime_error(path + ": the mesh has no triangles");
  return m;
}

// ---- the child process that runs Assimp --------------------------------------------------------------------
// What the child sends back: 'M', then the vertex and index counts and the arrays; or 'E' and the message.

void write_all(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) ::_exit(3);  // the parent went away
    p += n;
    size -= static_cast<std::size_t>(n);
  }
}

/// Caps the address space at what the process has mapped plus `extra` bytes: relative, because a sanitizer's
/// shadow memory is terabytes of mappings already. An allocation past it fails (std::bad_alloc).
void cap_address_space(std::size_t extra) {
  std::FILE* statm = std::fopen("/proc/self/statm", "r");
  if (statm == nullptr) return;
  unsigned long pages = 0;
  const bool read = std::fscanf(statm, "%lu", &pages) == 1;
  std::fclose(statm);
  if (!read) return;
  const rlim_t limit = static_cast<rlim_t>(pages) * static_cast<rlim_t>(::sysconf(_SC_PAGESIZE)) + extra;
  const rlimit r{limit, limit};
  ::setrlimit(RLIMIT_AS, &r);
}

#ifdef EZS_MESH_READER_SANITIZED
/// How the child ends when its sanitizer dies (a failed allocation, under the cap): the parent reports the exit.
constexpr int kSanitizerDeathExit = 4;
#endif

[[noreturn]] void child_reads(int fd, const std::string& path, const Eigen::Vector3d& scale) {
  // A fault dies by its signal, whatever handlers the parent installed (a test runner's, a sanitizer's).
  for (const int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) std::signal(sig, SIG_DFL);
  ::alarm(kMeshReadSeconds);  // a reader that loops or deadlocks is killed (SIGALRM) and reported as hung
  cap_address_space(kMeshReadMemoryMiB << 20);  // a reader that asks for too much is refused it
  // The child is Assimp's sandbox: its answer is the pipe, and every way it ends is the parent's error. What it
  // writes to stderr is not the user's (nor, under a sanitizer, is its report of a failed allocation, which dies
  // instead of throwing: the callback keeps a fuzzer's death handler from taking the child's end for its own).
  if (const int null_fd = ::open("/dev/null", O_WRONLY); null_fd >= 0) {
    ::dup2(null_fd, STDERR_FILENO);
    ::close(null_fd);
  }
#ifdef EZS_MESH_READER_SANITIZED
  __sanitizer_set_death_callback(+[] { ::_exit(kSanitizerDeathExit); });
#endif
  try {
    const TriangleMesh m = read_with_assimp(path, scale);
    const std::uint64_t counts[2] = {m.vertices.size(), m.triangles.size()};
    write_all(fd, "M", 1);
    write_all(fd, counts, sizeof counts);
    write_all(fd, m.vertices.data(), m.vertices.size() * sizeof(double));
    write_all(fd, m.triangles.data(), m.triangles.size() * sizeof(std::uint32_t));
  } catch (const std::bad_alloc&) {
    const std::string what = path + ": the mesh reader (Assimp) needs over " + std::to_string(kMeshReadMemoryMiB) +
                             " MiB for this file (it names more than the file holds): it is no mesh ezskiros can read";
    write_all(fd, "E", 1);
    write_all(fd, what.data(), what.size());
  } catch (const std::exception& e) {
    const std::string what = e.what();
    write_all(fd, "E", 1);
    write_all(fd, what.data(), what.size());
  }
  ::_exit(0);  // no destructors, no atexit handlers of the parent's
}

TriangleMesh from_child(const std::string& bytes, const std::string& path) {
  if (bytes.empty() || (bytes[0] == 'E'))
    throw std::runtime_error(bytes.empty() ? path + ": the mesh reader said nothing" : bytes.substr(1));
  std::uint64_t counts[2] = {0, 0};
  if (bytes[0] != 'M' || bytes.size() < 1 + sizeof counts)
    throw std::runtime_error(path + ": the mesh reader's answer is cut short");
  std::memcpy(counts, bytes.data() + 1, sizeof counts);
  const std::size_t expected = 1 + sizeof counts + counts[0] * sizeof(double) + counts[1] * sizeof(std::uint32_t);
  if (bytes.size() != expected) throw std::runtime_error(path + ": the mesh reader's answer is cut short");
  TriangleMesh m;
  m.vertices.resize(counts[0]);
  m.triangles.resize(counts[1]);
  std::memcpy(m.vertices.data(), bytes.data() + 1 + sizeof counts, counts[0] * sizeof(double));
  std::memcpy(m.triangles.data(), bytes.data() + 1 + sizeof counts + counts[0] * sizeof(double),
              counts[1] * sizeof(std::uint32_t));
  for (std::size_t i = 0; i < m.vertices.size(); i += 3) {
    const Eigen::Vector3d q(m.vertices[i], m.vertices[i + 1], m.vertices[i + 2]);
    m.min = i == 0 ? q : m.min.cwiseMin(q);
    m.max = i == 0 ? q : m.max.cwiseMax(q);
  }
  return m;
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
  // Assimp is a large parser of files from anywhere (a malformed COLLADA file made it dereference null: found by
  // the mesh fuzz target). It runs in a child process, so that its crash or hang is an error naming the file, not
  // the end of the run.
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error(path + ": cannot start the mesh reader: " + std::strerror(errno));
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error(path + ": cannot start the mesh reader: " + std::strerror(errno));
  }
  if (child == 0) {
    ::close(fds[0]);
    child_reads(fds[1], path, scale);
  }
  ::close(fds[1]);
  std::string bytes;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    bytes.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  // A signal, or a sanitizer's exit after its report: the reader did not finish (a hang ends by SIGALRM).
  if (WIFSIGNALED(status) || WEXITSTATUS(status) != 0) {
    const bool hung = WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM;
    throw std::runtime_error(path + ": the mesh reader (Assimp) " +
                             (hung ? "took over " + std::to_string(kMeshReadSeconds) + " s on this file"
                                   : "crashed on this file (" +
                                         (WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status))
                                                              : "exit " + std::to_string(WEXITSTATUS(status))) +
                                         ")") +
                             ": it is no mesh ezskiros can read");
  }
  return from_child(bytes, path);
}

}  // namespace ezs::planner
