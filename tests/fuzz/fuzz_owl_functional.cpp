// libFuzzer: the OWL Functional Syntax reader and the OWL 2 mapping to RDF, then the ontology builder and
// the header writer on what it read. (OWL/XML reaches the same mapping through fuzz_rdf_xml.)
#include <cstddef>
#include <cstdint>
#include <string>

#include "ezskiros/codegen/cpp_names.hpp"
#include "ezskiros/codegen/header_writer.hpp"
#include "ezskiros/ontology/ontology_builder.hpp"
#include "ezskiros/ontology/owl_functional_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    ezs::ontology::Diagnostics diag;
    const auto model = ezs::ontology::build_model({ezs::ontology::read_owl_functional_text(text, "fuzz.ofn")}, diag);
    (void)ezs::codegen::write_header(model, ezs::codegen::assign_cpp_names(model), {}, diag);
  } catch (const ezs::ontology::InputError&) {
  }
  return 0;
}
