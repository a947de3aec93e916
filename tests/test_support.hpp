// Shared helpers for the codegen tests.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "temp_file.hpp"

namespace ezs_test {

inline std::string data(const std::string& name) {
  return std::string(EZS_TEST_DATA) + "/" + name;
}

inline std::string shared(const std::string& rel) {
  return std::string(EZS_SHARED_DIR) + "/" + rel;
}

/// Tests that read ../shared skip (ctest SKIP_RETURN_CODE 77) when it is absent.
inline void require_shared() {
  if (!std::filesystem::exists(shared("owl/skiros.owl"))) {
    std::fprintf(stderr, "../shared/skiros2 is absent: skipped\n");
    std::exit(77);
  }
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The temporary files a write of `path` has left beside it (ezs::ontology::PendingWrite names them
/// .NAME.tmp-XXXXXX).
inline std::vector<std::string> temporaries_of(const std::string& path) {
  const std::filesystem::path p(path);
  const std::filesystem::path dir = p.parent_path().empty() ? std::filesystem::path(".") : p.parent_path();
  const std::string prefix = "." + p.filename().string() + ".tmp-";
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().filename().string().rfind(prefix, 0) == 0) found.push_back(e.path().string());
  return found;
}

}  // namespace ezs_test
