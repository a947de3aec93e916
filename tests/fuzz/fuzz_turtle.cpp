// libFuzzer: the Turtle reader, then the ontology builder and a world model built from what it read.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ezskiros/codegen/ontology_builder.hpp"
#include "ezskiros/codegen/turtle_reader.hpp"
#include "ezskiros/runtime/scene_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    ezs::codegen::Diagnostics diag;
    const auto graph = ezs::codegen::read_turtle_text(text, "fuzz.ttl");
    const auto model = ezs::codegen::build_model({graph}, diag);
    ezs::runtime::WorldModel world(model);
    ezs::runtime::add_scene_graph(world, graph);
    (void)ezs::runtime::scene_turtle(world);
  } catch (const ezs::codegen::InputError&) {
  }
  return 0;
}
