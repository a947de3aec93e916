#include "ezskiros/planner/urdf_resources.hpp"

#include <cstdlib>
#include <filesystem>

namespace ezs::planner {

namespace {

bool is_file(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::is_regular_file(p, ec);
}

}  // namespace

std::optional<std::string> resolve_resource(const std::string& uri, const std::string& urdf_dir,
                                            const std::vector<std::string>& package_paths) {
  namespace fs = std::filesystem;
  const std::string package = "package://", file = "file://";
  if (uri.rfind(package, 0) == 0) {
    const std::string rest = uri.substr(package.size());
    const std::string name = rest.substr(0, rest.find('/'));
    if (name.empty() || name == "." || name == ".." || rest.find("/../") != std::string::npos) return std::nullopt;
    for (const auto& dir : package_paths) {
      if (const fs::path p = fs::path(dir) / rest; is_file(p)) return p.string();
      // DIR may be the package itself.
      if (fs::path(dir).filename() == name)
        if (const fs::path p = fs::path(dir) / rest.substr(name.size() + 1); is_file(p)) return p.string();
    }
    return std::nullopt;
  }
  if (uri.rfind(file, 0) == 0)
    return is_file(uri.substr(file.size())) ? std::optional(uri.substr(file.size())) : std::nullopt;
  const fs::path p = fs::path(uri).is_absolute() ? fs::path(uri) : fs::path(urdf_dir) / uri;
  return is_file(p) ? std::optional(p.string()) : std::nullopt;
}

std::vector<std::string> ros_package_path() {
  std::vector<std::string> out;
  const char* v = std::getenv("ROS_PACKAGE_PATH");
  if (v == nullptr) return out;
  std::string s(v);
  for (std::size_t start = 0; start <= s.size();) {
    const std::size_t end = s.find(':', start);
    const std::string part = s.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!part.empty()) out.push_back(part);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

}  // namespace ezs::planner
