// Errors and warnings of the readers and the generator. Every message names the file and, where the input
// has one, the line (docs/hardening.md).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace ezs::ontology {

/// `text` on one line, for a terminal or a log: control characters (a line break, an escape sequence from an
/// input) are shown as <U+XXXX>, so no input can start a line that looks like another diagnostic.
std::string one_line(const std::string& text);

struct SourceLoc {
  std::string file;
  int line = 0;  // 0: the input format gives no line (e.g. a whole-file problem)
  [[nodiscard]] std::string str() const;
};

/// Input that cannot be used: unreadable, not well-formed, a missing import, a subClassOf cycle.
/// The tools exit with code 2 on it.
class InputError : public std::runtime_error {
 public:
  InputError(SourceLoc where, const std::string& message);
  [[nodiscard]] const SourceLoc& where() const { return where_; }

 private:
  SourceLoc where_;
};

/// Collects warnings (usable input with a problem worth telling) in the order they were found.
class Diagnostics {
 public:
  struct Warning {
    SourceLoc where;
    std::string message;
  };
  void warn(SourceLoc where, std::string message);
  /// "file:line: warning: message", one line each.
  [[nodiscard]] const std::vector<std::string>& warnings() const { return warnings_; }
  /// The same, with place and message apart (for a report that formats them itself).
  [[nodiscard]] const std::vector<Warning>& entries() const { return entries_; }

 private:
  std::vector<std::string> warnings_;
  std::vector<Warning> entries_;
};

}  // namespace ezs::ontology
