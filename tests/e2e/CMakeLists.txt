add_executable(test_e2e test_demo.cpp)
target_link_libraries(test_e2e PRIVATE ezskiros_library_sim ezs_doctest_main)
ezskiros_warnings(test_e2e)
doctest_discover_tests(test_e2e TEST_PREFIX "e2e.")

# The command line itself: the demo runs and writes its record.
add_test(NAME e2e.cli.demo COMMAND ezskiros demo --quiet --record ${CMAKE_CURRENT_BINARY_DIR}/demo_record.json)
set_tests_properties(e2e.cli.demo PROPERTIES PASS_REGULAR_EXPRESSION "task 'demo' succeeded")
