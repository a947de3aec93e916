// libFuzzer: the launch configuration file reader (YAML through yaml-cpp, then the project's own rules on keys,
// values, depth and size).
#include <cstddef>
#include <cstdint>
#include <string>

#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/runtime/config_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ezs::LaunchConfig config;
  try {
    ezs::runtime::read_config_text(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml", config);
  } catch (const ezs::ontology::InputError&) {
  }
  return 0;
}
