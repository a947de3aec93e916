#include "ezskiros/ontology/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <utility>
#include <vector>

#include "ezskiros/ontology/diagnostics.hpp"

namespace ezs::ontology {

namespace fs = std::filesystem;

namespace {

std::string directory_of(const std::string& path) {
  const fs::path dir = fs::path(path).parent_path();
  return dir.empty() ? std::string(".") : dir.string();
}

[[noreturn]] void fail(const std::string& path, const std::string& what, int err) {
  throw InputError({path, 0}, "cannot write " + what + ": " + std::strerror(err));
}

bool write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

PendingWrite::PendingWrite(std::string path, const std::string& text, std::string what)
    : path_(std::move(path)), what_(std::move(what)) {
  std::string pattern = directory_of(path_) + "/." + fs::path(path_).filename().string() + ".tmp-XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkostemp(name.data(), O_CLOEXEC);
  if (fd < 0) fail(path_, what_, errno);
  temp_ = name.data();
  // mkstemp creates the file 0600; an output file is as readable as any other the user writes.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  const bool ok = write_all(fd, text) && ::fsync(fd) == 0;
  const int err = errno;
  ::close(fd);
  if (!ok) {
    ::unlink(temp_.c_str());
    temp_.clear();
    fail(path_, what_, err);
  }
}

PendingWrite::PendingWrite(PendingWrite&& other) noexcept
    : path_(std::move(other.path_)), what_(std::move(other.what_)), temp_(std::exchange(other.temp_, {})) {}

PendingWrite::~PendingWrite() {
  if (!temp_.empty()) ::unlink(temp_.c_str());
}

void PendingWrite::commit() {
  if (temp_.empty()) throw InputError({path_, 0}, "cannot write " + what_ + ": already written");
  // rename() replaces a symlink at the target itself, never the file it points to.
  if (std::rename(temp_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp_.c_str());
    temp_.clear();
    fail(path_, what_, err);
  }
  temp_.clear();
  const int dir = ::open(directory_of(path_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

void write_atomically(const std::string& path, const std::string& text, const std::string& what) {
  PendingWrite(path, text, what).commit();
}

}  // namespace ezs::ontology
