#include "ezskiros/ontology/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <string>

#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/ontology/limits.hpp"

namespace ezs::ontology {

namespace {

/// Closes the file read_input_file opened, however it leaves.
struct Descriptor {
  int fd;
  explicit Descriptor(int d) : fd(d) {}
  ~Descriptor() { ::close(fd); }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
};

[[noreturn]] void too_large(const std::string& path, const std::string& size, std::size_t limit) {
  throw InputError({path, 0}, "a file of " + size + " bytes; " + limits::limit_text(limit));
}

}  // namespace

std::string read_input_file(const std::string& path, std::size_t limit) {
  // O_NONBLOCK for the open only: a FIFO without a writer opens at once (and reads as empty) instead of waiting.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) throw InputError({path, 0}, "cannot open file");
  const Descriptor file{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw InputError({path, 0}, "cannot open file");
  if (S_ISDIR(st.st_mode)) throw InputError({path, 0}, "a directory, not a file");
  // A regular file is refused from its size, before a byte is read.
  if (S_ISREG(st.st_mode) && static_cast<std::uintmax_t>(st.st_size) > limit)
    too_large(path, std::to_string(st.st_size), limit);
  if (const int flags = ::fcntl(fd, F_GETFL); flags >= 0) (void)::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  // Anything else (a pipe, /dev/zero) is measured as read, and never read past the limit: a stream without an
  // end was read whole into memory.
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError({path, 0}, "cannot read file");
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > limit) too_large(path, "more than " + std::to_string(limit), limit);
  }
  return text;
}

}  // namespace ezs::ontology
