# The ontology model (OWL RDF/XML via libxml2, Turtle via serd) and the header generator.
find_package(LibXml2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SERD REQUIRED IMPORTED_TARGET serd-0)

add_library(ezskiros_ontology STATIC
  src/atomic_file.cpp
  src/diagnostics.cpp
  src/iri.cpp
  src/rdf_xml_reader.cpp
  src/turtle_reader.cpp
  src/ontology_model.cpp
  src/ontology_builder.cpp
  src/ontology_loader.cpp
  src/prefixes.cpp
  src/cpp_names.cpp
  src/cpp_text.cpp
  src/input_file.cpp
  src/header_writer.cpp
  src/generate.cpp)
add_library(ezskiros::ontology ALIAS ezskiros_ontology)
target_include_directories(ezskiros_ontology PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ezskiros_ontology PRIVATE LibXml2::LibXml2 PkgConfig::SERD)
ezskiros_warnings(ezskiros_ontology)

add_executable(ezskiros-gen tools/ezskiros_gen.cpp)
target_link_libraries(ezskiros-gen PRIVATE ezskiros_ontology)
ezskiros_warnings(ezskiros-gen)
set_target_properties(ezskiros-gen PROPERTIES EXPORT_NAME ezskiros-gen)
