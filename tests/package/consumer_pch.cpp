// Compiled with the ontology's precompiled header (ezskiros_add_ontology(... PRECOMPILE_HEADER)): nothing here
// includes <ezskiros/onto/skiros.hpp>, yet its types are known.
static_assert(std::derived_from<cora::Robot, sumo::Device>);

int main() {
  return ezs_gen_skiros::set::class_count > 0 ? 0 : 1;
}
