// Writing an output file whole or not at all (headers, records, replay pages): the text goes to a fresh
// temporary file in the target's directory (mkstemp: a new name, created with O_EXCL, so a symlink planted
// there is never followed), is flushed to disk, then renamed over the target. A reader never sees half a
// file; a failure leaves the previous one and removes the temporary.
#pragma once

#include <string>

namespace ezs::ontology {

/// One prepared write: the temporary holds the whole text; commit() renames it over the target. Until then
/// the target is untouched; a write never committed removes its temporary.
class PendingWrite {
 public:
  /// Throws InputError naming `path` ("cannot write <what>: <reason>") when the temporary cannot be made.
  PendingWrite(std::string path, const std::string& text, std::string what);
  PendingWrite(PendingWrite&& other) noexcept;
  PendingWrite(const PendingWrite&) = delete;
  PendingWrite& operator=(const PendingWrite&) = delete;
  PendingWrite& operator=(PendingWrite&&) = delete;
  ~PendingWrite();

  /// Renames the temporary over the target and flushes the directory. Throws InputError on failure (the
  /// target is then unchanged).
  void commit();
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_, what_, temp_;
};

/// PendingWrite(path, text, what).commit().
void write_atomically(const std::string& path, const std::string& text, const std::string& what = "the file");

}  // namespace ezs::ontology
