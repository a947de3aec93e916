add_executable(test_codegen
  test_cpp_names.cpp
  test_header_writer.cpp
  test_generate.cpp
  test_hostile_names.cpp)
target_link_libraries(test_codegen PRIVATE ezskiros_codegen ezskiros_gen_command ezs_doctest_main)
target_compile_definitions(test_codegen PRIVATE
  EZS_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/ontology/data"
  EZS_SHARED_DIR="${EZS_SHARED_DIR}"
  EZS_PROJECT_ONTOLOGY="${PROJECT_SOURCE_DIR}/ontologies/ezskiros.ttl"
  EZS_INCLUDE_DIR="${PROJECT_SOURCE_DIR}/include"
  EZS_TEST_GXX="${EZS_g++_PATH}"
  EZS_TEST_CLANGXX="${EZS_clang++_PATH}")
ezskiros_warnings(test_codegen)
doctest_discover_tests(test_codegen TEST_PREFIX "codegen." PROPERTIES SKIP_RETURN_CODE 77)

# The generated headers compile under both compilers, and their traits say what the ontology says.
get_target_property(onto_header ezskiros_onto EZS_GENERATED_HEADER)
get_filename_component(onto_include ${onto_header} DIRECTORY)
get_filename_component(onto_include ${onto_include}/../.. ABSOLUTE)
ezskiros_compile_test(NAME generated_project_ontology SOURCE generated_project_ontology.cpp EXPECT pass
  INCLUDES ${PROJECT_SOURCE_DIR}/include ${onto_include})

if(EXISTS ${EZS_SHARED_DIR}/owl/skiros.owl)
  # The six real SkiROS2 files, as users have them.
  set(skiros2_six
    ${EZS_SHARED_DIR}/owl/skiros.owl
    ${EZS_SHARED_DIR}/owl/skirosExtra.owl
    ${EZS_SHARED_DIR}/owl/IEEE-1872-2015/RParts.owl
    ${EZS_SHARED_DIR}/owl/IEEE-1872-2015/cora.owl
    ${EZS_SHARED_DIR}/owl/IEEE-1872-2015/coraX.owl
    ${EZS_SHARED_DIR}/owl/IEEE-1872-2015/sumo.owl)
  # What a translation unit including the skill library's headers needs, after a generated <ezskiros/onto/skiros.hpp>.
  set(library_includes ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/skills/library/include
    ${PROJECT_SOURCE_DIR}/skills/runtime/include ${PROJECT_SOURCE_DIR}/ontology/include)
  # All six real SkiROS2 files, given in an order that is not their import order.
  ezskiros_add_ontology(ezs_test_skiros2_real NAME skiros2_real OWL
    ${EZS_SHARED_DIR}/owl/IEEE-1872-2015/cora.owl
    ${EZS_SHARED_DIR}/owl/skirosExtra.owl
    ${EZS_SHARED_DIR}/owl/IEEE-1872-2015/sumo.owl
    ${EZS_SHARED_DIR}/owl/skiros.owl
    ${EZS_SHARED_DIR}/owl/IEEE-1872-2015/RParts.owl
    ${EZS_SHARED_DIR}/owl/IEEE-1872-2015/coraX.owl)
  ezskiros_compile_test(NAME generated_skiros2_real SOURCE generated_skiros2_real.cpp EXPECT pass
    INCLUDES ${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR}/ezs_test_skiros2_real/include)
  # The same six files with ontologies/ezskiros.ttl as an overlay, generated under the name the library
  # includes (<ezskiros/onto/skiros.hpp>): the library's skills compile against it.
  ezskiros_add_ontology(ezs_test_skiros2_overlay NAME skiros OWL
    ${skiros2_six} ${PROJECT_SOURCE_DIR}/ontologies/ezskiros.ttl)
  ezskiros_compile_test(NAME library_on_real_skiros2 SOURCE library_on_real_skiros2.cpp EXPECT pass
    INCLUDES ${CMAKE_CURRENT_BINARY_DIR}/ezs_test_skiros2_overlay/include ${library_includes})
  # Overlapping ontologies: one header for the closure works; two overlapping headers fail with the fix named.
  ezskiros_add_ontology(ezs_test_robi_closure NAME skiros OWL
    ${EZS_SHARED_DIR}/scenes/pyrobosim_robi_robot_description.owl
    ${skiros2_six} ${PROJECT_SOURCE_DIR}/ontologies/ezskiros.ttl)
  ezskiros_compile_test(NAME overlapping_closure SOURCE overlapping_closure.cpp EXPECT pass
    INCLUDES ${CMAKE_CURRENT_BINARY_DIR}/ezs_test_robi_closure/include ${library_includes})
  ezskiros_compile_fail_test(SOURCE compile_fail/overlapping_headers.cpp
    INCLUDES ${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR}/ezs_test_skiros2_real/include ${onto_include})
else()
  add_test(NAME compile.generated_skiros2_real.skipped
    COMMAND ${CMAKE_COMMAND} -E echo "../shared/skiros2 is absent: skipped")
  set_tests_properties(compile.generated_skiros2_real.skipped PROPERTIES SKIP_REGULAR_EXPRESSION "skipped")
endif()
