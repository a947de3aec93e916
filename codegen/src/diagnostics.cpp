#include "ezskiros/codegen/diagnostics.hpp"

namespace ezs::codegen {

std::string SourceLoc::str() const {
  if (line > 0) return file + ":" + std::to_string(line);
  return file;
}

InputError::InputError(SourceLoc where, const std::string& message)
    : std::runtime_error(where.str() + ": error: " + message), where_(std::move(where)) {}

void Diagnostics::warn(SourceLoc where, std::string message) {
  warnings_.push_back((where.file.empty() ? std::string() : where.str() + ": ") + "warning: " + std::move(message));
}

}  // namespace ezs::codegen
