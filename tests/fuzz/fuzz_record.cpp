// libFuzzer: a run record as `ezskiros view` and `ezskiros plot` read it: parsed, checked, and turned into
// the plot script (gnuplot itself is not run). Anything but a clean refusal (InputError) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ezskiros/ontology/diagnostics.hpp"
#include "plots.hpp"
#include "record_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto record = ezs::viewer::parse_record(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
    (void)ezs::viewer::plot_script(record, "joints.png", "planning.png");
  } catch (const ezs::ontology::InputError&) {
  }
  return 0;
}
