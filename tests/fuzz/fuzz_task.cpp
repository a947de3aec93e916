// libFuzzer: the task-file reader.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/runtime/task.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)ezs::runtime::read_task_text(std::string(reinterpret_cast<const char*>(data), size), "fuzz.xml");
  } catch (const ezs::ontology::InputError&) {
  }
  return 0;
}
