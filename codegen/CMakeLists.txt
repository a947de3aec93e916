# The header generator: C++ names and text for ontology names, the header and digest writers, and the
# `gen` command. Only programs that write headers link it (the ezskiros app and ezskiros-gen).
add_library(ezskiros_codegen STATIC
  src/cpp_names.cpp
  src/cpp_text.cpp
  src/header_writer.cpp
  src/generate.cpp)
add_library(ezskiros::codegen ALIAS ezskiros_codegen)
target_include_directories(ezskiros_codegen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ezskiros_codegen PUBLIC ezskiros_ontology)
ezskiros_warnings(ezskiros_codegen)

add_executable(ezskiros-gen tools/ezskiros_gen.cpp)
target_link_libraries(ezskiros-gen PRIVATE ezskiros_codegen)
ezskiros_warnings(ezskiros-gen)
set_target_properties(ezskiros-gen PROPERTIES EXPORT_NAME ezskiros-gen)
