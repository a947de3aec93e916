# The command layer (skills/app): each command's options, usage errors, --help and exit codes.
add_executable(test_app test_check_command.cpp test_command_line.cpp)
target_link_libraries(test_app PRIVATE ezskiros_check_command ezskiros_gen_command ezs_doctest_main)
target_compile_definitions(test_app PRIVATE
  EZS_DEMO_DIR="${PROJECT_SOURCE_DIR}/skills/app/demo"
  EZS_PROJECT_ONTOLOGY="${PROJECT_SOURCE_DIR}/ontologies/ezskiros.ttl"
  EZS_SHARED_DIR="${EZS_SHARED_DIR}"
  EZS_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/ontology/data")
ezskiros_warnings(test_app)
doctest_discover_tests(test_app TEST_PREFIX "app." PROPERTIES SKIP_RETURN_CODE 77)

# The programs themselves: usage errors exit 64 everywhere; ezskiros-gen is `gen` alone; --help exits 0.
add_test(NAME app.cli.unknown_command COMMAND ezskiros frobnicate)
set_tests_properties(app.cli.unknown_command PROPERTIES WILL_FAIL TRUE)
add_test(NAME app.cli.no_command COMMAND ${CMAKE_COMMAND} -E env $<TARGET_FILE:ezskiros>)
set_tests_properties(app.cli.no_command PROPERTIES WILL_FAIL TRUE)
add_test(NAME app.cli.help COMMAND ezskiros --help)
set_tests_properties(app.cli.help PROPERTIES PASS_REGULAR_EXPRESSION "gen.*check.*run.*demo")
add_test(NAME app.cli.gen_help COMMAND ezskiros-gen --help)
set_tests_properties(app.cli.gen_help PROPERTIES PASS_REGULAR_EXPRESSION "--owl")
