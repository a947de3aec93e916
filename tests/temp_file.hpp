// Temporary files and directories of one test process, removed at scope exit. Their names hold the process's id:
// ctest runs test cases in parallel processes, and two that wrote one file read each other's.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace ezs_test {

/// `name` under the system temp dir, made this process's own: ezs_test_NAME_PID, the id before the extension
/// (`name`'s from its first dot), which readers look at.
inline std::filesystem::path temp_path(const std::string& name) {
  const auto dot = name.find('.');
  const std::string ext = dot == std::string::npos ? "" : name.substr(dot);
  return std::filesystem::temp_directory_path() /
         ("ezs_test_" + name.substr(0, dot) + "_" + std::to_string(::getpid()) + ext);
}

/// A file of `text` (`name` ends in the extension a reader may look at), removed at scope exit.
struct TempFile {
  std::string path;
  TempFile(const std::string& name, const std::string& text) : path(temp_path(name).string()) {
    std::ofstream(path, std::ios::binary) << text;
  }
  ~TempFile() { std::filesystem::remove(path); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
};

/// A fresh directory, removed with what it holds at scope exit.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& name) : path(temp_path(name)) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] std::string file(const std::string& name) const { return (path / name).string(); }
  void write(const std::string& name, const std::string& text) const { std::ofstream(path / name) << text; }
};

}  // namespace ezs_test
