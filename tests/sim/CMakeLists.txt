add_executable(test_sim test_kinematics.cpp test_planner_sim.cpp)
target_link_libraries(test_sim PRIVATE ezskiros_sim ezs_doctest_main)
ezskiros_warnings(test_sim)
doctest_discover_tests(test_sim TEST_PREFIX "sim.")
