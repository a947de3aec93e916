#include "ezskiros/ontology/diagnostics.hpp"

#include <cstdio>

namespace ezs::ontology {

/// A message goes to a terminal or a log one line per diagnostic: a line break or an escape sequence from
/// an input (an IRI, a file name) must not start a line that looks like another diagnostic or drive the
/// terminal. Control characters are shown as <U+XXXX>; everything else is kept.
std::string one_line(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7f) {
      char buf[12];
      std::snprintf(buf, sizeof buf, "<U+%04X>", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += ch;
    }
  }
  return out;
}

std::string SourceLoc::str() const {
  if (line > 0) return file + ":" + std::to_string(line);
  return file;
}

InputError::InputError(SourceLoc where, const std::string& message)
    : std::runtime_error(one_line(where.str()) + ": error: " + one_line(message)), where_(std::move(where)) {}

void Diagnostics::warn(SourceLoc where, std::string message) {
  warnings_.push_back((where.file.empty() ? std::string() : one_line(where.str()) + ": ") +
                      "warning: " + one_line(message));
  entries_.push_back({std::move(where), std::move(message)});
}

}  // namespace ezs::ontology
