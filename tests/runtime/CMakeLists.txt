add_executable(test_runtime test_world_model.cpp test_task_reader.cpp test_grounding.cpp test_launch_checks.cpp test_task_state.cpp
  test_config_checks.cpp
  test_scene_value_checks.cpp
  test_processors.cpp test_executor.cpp test_condition_kinds.cpp
  test_description_warnings.cpp test_sequence_restarts.cpp test_start_elements.cpp test_class_lattice.cpp)
target_link_libraries(test_runtime PRIVATE ezskiros_runtime ezskiros_library ezskiros_library_wm ezs_doctest_main)
target_compile_definitions(test_runtime PRIVATE
  EZS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  EZS_SHARED_DIR="${EZS_SHARED_DIR}"
  EZS_DEMO_DIR="${PROJECT_SOURCE_DIR}/skills/app/demo"
  EZS_PROJECT_ONTOLOGY="${PROJECT_SOURCE_DIR}/ontologies/ezskiros.ttl")
ezskiros_warnings(test_runtime)
doctest_discover_tests(test_runtime TEST_PREFIX "runtime." PROPERTIES SKIP_RETURN_CODE 77)
