// Reading a run record (docs/record-format.md) for the viewer and the plots: parsed, and checked for what
// they rely on, so a bad record is refused with its file and line instead of a blank page.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace ezs::viewer {

struct RecordFile {
  std::string path;
  std::string text;     // as read: the page embeds it
  nlohmann::json json;  // parsed
};

/// Throws ontology::InputError ("FILE:LINE: error: ...") for unreadable files, malformed JSON, other formats
/// and records whose fields are missing, of the wrong type, or out of time order.
RecordFile read_record(const std::string& path);

/// The same for a record's text, named `path` in messages.
RecordFile parse_record(std::string text, const std::string& path);

/// The line (1-based) where the value at `pointer` starts in `text`, a well-formed JSON document (0 if absent).
int line_of(const std::string& text, const nlohmann::json::json_pointer& pointer);

}  // namespace ezs::viewer
