# The ontology part: triples, IRIs, the readers (RDF/XML via libxml2; Turtle, TriG, N-Triples and N-Quads via
# serd) and format detection, the ontology model and loader, errors with file and line, input limits and atomic
# writes. Everything that reads or writes files uses it; it knows nothing of C++ headers (that is codegen/).
find_package(LibXml2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SERD REQUIRED IMPORTED_TARGET serd-0)

add_library(ezskiros_ontology STATIC
  src/atomic_file.cpp
  src/diagnostics.cpp
  src/input_file.cpp
  src/iri.cpp
  src/owl_functional_reader.cpp
  src/owl_structure.cpp
  src/owl_xml_reader.cpp
  src/rdf_file.cpp
  src/rdf_format.cpp
  src/rdf_xml_reader.cpp
  src/turtle_reader.cpp
  src/xml_lines.cpp
  src/ontology_model.cpp
  src/ontology_builder.cpp
  src/ontology_loader.cpp
  src/prefixes.cpp)
add_library(ezskiros::ontology ALIAS ezskiros_ontology)
target_include_directories(ezskiros_ontology PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ezskiros_ontology PRIVATE LibXml2::LibXml2 PkgConfig::SERD)
ezskiros_warnings(ezskiros_ontology)
