// The launch report: every problem found, with its file and line. Text groups problems by file; JSON is
// stable (documented in docs/launch-checks.md).
#pragma once

#include <string>
#include <vector>

namespace ezs::runtime {

enum class Severity { error, warning };

struct Problem {
  Severity severity = Severity::error;
  std::string code;  // a section of docs/troubleshooting.md
  std::string file;
  int line = 0;
  std::string message;
};

struct Report {
  std::vector<Problem> problems;
  /// What the checks did that a reader may want to know, not a problem: "compound skill 'stow': 2 trace(s)...".
  std::vector<std::string> notes;
  void error(std::string code, std::string file, int line, std::string message) {
    problems.push_back({Severity::error, std::move(code), std::move(file), line, std::move(message)});
  }
  void warning(std::string code, std::string file, int line, std::string message) {
    problems.push_back({Severity::warning, std::move(code), std::move(file), line, std::move(message)});
  }
  [[nodiscard]] bool has_errors() const;
  [[nodiscard]] std::size_t count(Severity s) const;
};

/// Problems grouped by file (in first-seen order), sorted by line within a file:
///   scene.ttl
///     scene.ttl:12: error: ... [unknown-class]
/// then the notes ("note: ..."), then the counts.
std::string format_text(const Report& r);
/// {"errors": N, "warnings": M, "problems": [{"severity","code","file","line","message"}...], "notes": [...]}
std::string format_json(const Report& r);

}  // namespace ezs::runtime
