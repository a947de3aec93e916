# Ports of public SkiROS2 skill descriptions (tests/port/*.hpp name their upstream files), compiled against the
# project ontology, and the planning example run on a small scene.
add_executable(test_port test_port.cpp test_turtlesim_port.cpp)
target_include_directories(test_port PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_port PRIVATE ezskiros_runtime ezskiros_library ezs_doctest_main)
target_compile_definitions(test_port PRIVATE EZS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}" EZS_SHARED_DIR="${EZS_SHARED_DIR}"
  EZS_DEMO_DIR="${PROJECT_SOURCE_DIR}/skills/app/demo"
  EZS_PROJECT_ONTOLOGY="${PROJECT_SOURCE_DIR}/ontologies/ezskiros.ttl")
ezskiros_warnings(test_port)
doctest_discover_tests(test_port TEST_PREFIX "port.")

# Upstream's own mistakes the ports found, put back: rejected with the diagnostic named (g++, clang++, clangd).
get_target_property(onto_header ezskiros_onto EZS_GENERATED_HEADER)
get_filename_component(onto_include ${onto_header} DIRECTORY)
get_filename_component(onto_include ${onto_include}/../.. ABSOLUTE)
file(GLOB port_compile_fail_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/*.cpp)
foreach(src IN LISTS port_compile_fail_sources)
  ezskiros_compile_fail_test(SOURCE ${src} INCLUDES ${PROJECT_SOURCE_DIR}/include ${onto_include} ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
