# The readers, the model builder and the loader (ontology/), over the files in data/ and the real SkiROS2 set.
add_executable(test_ontology
  test_rdf_xml_reader.cpp
  test_turtle_reader.cpp
  test_ontology_builder.cpp
  test_ontology_loader.cpp
  test_skiros2_real.cpp
  test_rdf_formats.cpp
  test_w3c_rdf.cpp)
target_link_libraries(test_ontology PRIVATE ezskiros_ontology ezs_doctest_main)
target_compile_definitions(test_ontology PRIVATE
  EZS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  EZS_SHARED_DIR="${EZS_SHARED_DIR}"
  EZS_PROJECT_ONTOLOGY="${PROJECT_SOURCE_DIR}/ontologies/ezskiros.ttl")
ezskiros_warnings(test_ontology)
doctest_discover_tests(test_ontology TEST_PREFIX "ontology." PROPERTIES SKIP_RETURN_CODE 77)
