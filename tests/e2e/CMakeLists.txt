add_executable(test_e2e test_demo.cpp test_signals.cpp test_many_steps.cpp test_scene_robot.cpp test_record_tree.cpp test_reach.cpp test_start_collision.cpp)
find_package(nlohmann_json REQUIRED)
target_link_libraries(test_e2e PRIVATE ezskiros_library_sim ezs_doctest_main nlohmann_json::nlohmann_json)
# The tests of a user's own robot edit the demo arm's URDF as the simulation's tests do (tests/sim/edited_arm.hpp).
target_include_directories(test_e2e PRIVATE ${PROJECT_SOURCE_DIR}/tests/sim)
target_compile_definitions(test_e2e PRIVATE EZS_APP="$<TARGET_FILE:ezskiros>" EZS_E2E_WORK="${CMAKE_CURRENT_BINARY_DIR}"
  EZS_ARM7_URDF="${PROJECT_SOURCE_DIR}/tests/sim/data/ezs_arm7.urdf"
  EZS_PROJECT_ONTOLOGY="${PROJECT_SOURCE_DIR}/ontologies/ezskiros.ttl" EZS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  EZS_SHARED_DIR="${EZS_SHARED_DIR}")
add_dependencies(test_e2e ezskiros)
ezskiros_warnings(test_e2e)
doctest_discover_tests(test_e2e TEST_PREFIX "e2e." PROPERTIES SKIP_RETURN_CODE 77)

# The command line itself: the demo runs and writes its record.
add_test(NAME e2e.cli.demo COMMAND ezskiros demo --quiet --record ${CMAKE_CURRENT_BINARY_DIR}/demo_record.json)
set_tests_properties(e2e.cli.demo PROPERTIES PASS_REGULAR_EXPRESSION "task 'demo' succeeded")

# ezs::launch<...>: a user's own launcher with a primitive skill of theirs (description and implementation):
# its check is clean and its run executes the user's implementation to success.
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
  COMMAND launcher_example run --scene ${PROJECT_SOURCE_DIR}/skills/app/demo/workcell.turtle
          --task ${CMAKE_CURRENT_BINARY_DIR}/inspect_task.xml)
set_tests_properties(e2e.launcher.run_user_skill PROPERTIES PASS_REGULAR_EXPRESSION
  "inspected skiros:Product-9 on skiros:TableSpot-6.*task 'look' succeeded")

# The launcher's list at compile time: a listed primitive needs its implementation; no library name reused.
get_target_property(onto_header ezskiros_onto EZS_GENERATED_HEADER)
get_filename_component(onto_include ${onto_header} DIRECTORY)
get_filename_component(onto_include ${onto_include}/../.. ABSOLUTE)
set(launcher_test_includes ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/skills/app/include
    ${PROJECT_SOURCE_DIR}/skills/library/include ${PROJECT_SOURCE_DIR}/skills/runtime/include
    ${PROJECT_SOURCE_DIR}/ontology/include ${onto_include})
file(GLOB launch_compile_fail CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/*.cpp)
foreach(src IN LISTS launch_compile_fail)
  ezskiros_compile_fail_test(SOURCE ${src} INCLUDES ${launcher_test_includes})
endforeach()
