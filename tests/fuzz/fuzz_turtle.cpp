// libFuzzer: the Turtle reader, then the ontology builder and a world model built from what it read.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ezskiros/ontology/ontology_builder.hpp"
#include "ezskiros/ontology/turtle_reader.hpp"
#include "ezskiros/runtime/scene_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    ezs::ontology::Diagnostics diag;
    const auto graph = ezs::ontology::read_turtle_text(text, "fuzz.ttl");
    const auto model = ezs::ontology::build_model({graph}, diag);
    ezs::runtime::WorldModel world(model);
    ezs::runtime::add_scene_graph(world, graph);
    (void)ezs::runtime::scene_turtle(world);
  } catch (const ezs::ontology::InputError&) {
  }
  return 0;
}
