add_executable(test_sim test_convex_hull.cpp test_finger_travel.cpp test_kinematics.cpp test_mesh_files.cpp test_ode_geometry.cpp test_planner_sim.cpp test_redundant_arm.cpp test_scene_overlaps.cpp test_srdf.cpp test_tool_clearance.cpp test_urdf_input.cpp test_urdf_values.cpp)
target_link_libraries(test_sim PRIVATE ezskiros_sim ezs_doctest_main)
get_filename_component(EZS_ROBOTS_DIR ${PROJECT_SOURCE_DIR}/../shared/robots ABSOLUTE)
target_compile_definitions(test_sim PRIVATE EZS_ROBOTS_DIR="${EZS_ROBOTS_DIR}"
                                           EZS_ARM7_URDF="${CMAKE_CURRENT_SOURCE_DIR}/data/ezs_arm7.urdf"
                                           EZS_BAD_INPUTS="${PROJECT_SOURCE_DIR}/tests/bad_inputs")
ezskiros_warnings(test_sim)
doctest_discover_tests(test_sim TEST_PREFIX "sim.")
