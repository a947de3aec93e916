// `ezskiros gen` / `ezskiros-gen`: the command line of the generator, shared by both executables.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace ezs::codegen {

/// Runs the generator with `args` (without the program name). Exit codes: 0 written, 1 usage error,
/// 2 unusable input (nothing is written then).
int generator_main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace ezs::codegen
