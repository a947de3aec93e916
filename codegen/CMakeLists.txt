# The header generator: C++ names and text for ontology names, the header and digest writers, and the
# the generation the `gen` command runs (its command line is skills/app's). Only programs that write headers
# link it (the ezskiros app and ezskiros-gen).
add_library(ezskiros_codegen STATIC
  src/cpp_names.cpp
  src/cpp_text.cpp
  src/header_writer.cpp
  src/generate.cpp)
add_library(ezskiros::codegen ALIAS ezskiros_codegen)
target_include_directories(ezskiros_codegen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ezskiros_codegen PUBLIC ezskiros_ontology)
ezskiros_warnings(ezskiros_codegen)

