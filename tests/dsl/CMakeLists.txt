# The DSL: compile-fail tests (diagnostic text asserted under g++, clang++ and clangd, each with a clean twin),
# and run-time tests of the trace and the rules.
get_target_property(onto_header ezskiros_onto EZS_GENERATED_HEADER)
get_filename_component(onto_include ${onto_header} DIRECTORY)
get_filename_component(onto_include ${onto_include}/../.. ABSOLUTE)
set(EZS_DSL_TEST_INCLUDES ${PROJECT_SOURCE_DIR}/include ${onto_include})

file(GLOB compile_fail_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/*.cpp)
foreach(src IN LISTS compile_fail_sources)
  ezskiros_compile_fail_test(SOURCE ${src} INCLUDES ${EZS_DSL_TEST_INCLUDES})
endforeach()

ezskiros_compile_test(NAME dsl_all_condition_kinds SOURCE conditions_all_kinds.cpp EXPECT pass
  INCLUDES ${EZS_DSL_TEST_INCLUDES})

# Subsumption semantics over a small test ontology with unions, multiple inheritance and equivalences.
ezskiros_add_ontology(ezs_test_semantics NAME semantics
  OWL ${PROJECT_SOURCE_DIR}/tests/ontology/data/base.owl ${PROJECT_SOURCE_DIR}/tests/ontology/data/typing_extra.ttl)
ezskiros_compile_test(NAME dsl_subsumption_semantics SOURCE semantics.cpp EXPECT pass
  INCLUDES ${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR}/ezs_test_semantics/include)

add_executable(test_dsl test_trace.cpp test_tree.cpp test_description_rules.cpp)
target_link_libraries(test_dsl PRIVATE ezskiros_onto ezs_doctest_main)
ezskiros_warnings(test_dsl)
doctest_discover_tests(test_dsl TEST_PREFIX "dsl.")

ezskiros_compile_test(NAME dsl_links_without_libraries SOURCE links_without_libraries.cpp EXPECT pass LINK
  INCLUDES ${EZS_DSL_TEST_INCLUDES})
