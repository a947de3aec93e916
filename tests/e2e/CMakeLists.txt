add_executable(test_e2e test_demo.cpp test_signals.cpp)
find_package(nlohmann_json REQUIRED)
target_link_libraries(test_e2e PRIVATE ezskiros_library_sim ezs_doctest_main nlohmann_json::nlohmann_json)
target_compile_definitions(test_e2e PRIVATE EZS_APP="$<TARGET_FILE:ezskiros>" EZS_E2E_WORK="${CMAKE_CURRENT_BINARY_DIR}"
  EZS_PROJECT_ONTOLOGY="${PROJECT_SOURCE_DIR}/ontologies/ezskiros.ttl")
add_dependencies(test_e2e ezskiros)
ezskiros_warnings(test_e2e)
doctest_discover_tests(test_e2e TEST_PREFIX "e2e.")

# The command line itself: the demo runs and writes its record.
add_test(NAME e2e.cli.demo COMMAND ezskiros demo --quiet --record ${CMAKE_CURRENT_BINARY_DIR}/demo_record.json)
set_tests_properties(e2e.cli.demo PROPERTIES PASS_REGULAR_EXPRESSION "task 'demo' succeeded")

# ezs::launch<...>: a user's own launcher with a skill of theirs; its check finds an inferred parameter of it
# that the scene cannot ground.
add_executable(launcher_example launcher_example.cpp)
target_link_libraries(launcher_example PRIVATE ezskiros::launcher)
ezskiros_warnings(launcher_example)
add_test(NAME e2e.launcher.check_clean
  COMMAND launcher_example check --scene ${PROJECT_SOURCE_DIR}/skills/app/demo/workcell.turtle
          --task ${PROJECT_SOURCE_DIR}/skills/app/demo/pick_and_place.xml)
set_tests_properties(e2e.launcher.check_clean PROPERTIES PASS_REGULAR_EXPRESSION "^0 error\\(s\\), 0 warning\\(s\\)")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/inspect_task.xml
  "<task name=\"look\">\n  <skill type=\"inspect\" Object=\"skiros:Product-9\"/>\n</task>\n")
add_test(NAME e2e.launcher.run_user_skill
  COMMAND launcher_example run --quiet --scene ${PROJECT_SOURCE_DIR}/skills/app/demo/workcell.turtle
          --task ${CMAKE_CURRENT_BINARY_DIR}/inspect_task.xml)
set_tests_properties(e2e.launcher.run_user_skill PROPERTIES PASS_REGULAR_EXPRESSION "no implementation of primitive 'inspect'")
set_tests_properties(e2e.launcher.run_user_skill PROPERTIES WILL_FAIL FALSE)
