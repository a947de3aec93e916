// Writing an output file whole or not at all: to a temporary file next to it, then renamed over it, so a
// reader never sees half a file and a failure leaves the previous one (headers, records, replay pages).
#pragma once

#include <string>

namespace ezs::codegen {

/// Throws InputError naming `path` ("cannot write ...") when the file cannot be written or renamed.
void write_atomically(const std::string& path, const std::string& text, const std::string& what = "the file");

}  // namespace ezs::codegen
