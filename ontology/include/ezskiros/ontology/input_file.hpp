// Reading an input file whole, refusing one larger than its limit before reading it.
#pragma once

#include <cstddef>
#include <string>

namespace ezs::ontology {

/// The bytes of `path`. Throws InputError naming it when it cannot be opened or holds more than `limit` bytes.
std::string read_input_file(const std::string& path, std::size_t limit);

}  // namespace ezs::ontology
