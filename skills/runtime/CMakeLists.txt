# The run-time side: world model and scenes, task files, grounding, the launch checker.
find_package(LibXml2 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(yaml-cpp REQUIRED)
add_library(ezskiros_runtime STATIC
  src/world_model.cpp
  src/frames.cpp
  src/scene_io.cpp
  src/class_lattice.cpp
  src/task_reader.cpp
  src/condition_eval.cpp
  src/grounding.cpp
  src/literals.cpp
  src/report.cpp
  src/description_warnings.cpp
  src/sequence_restarts.cpp
  src/launch_checker.cpp
  src/drift_checks.cpp
  src/scene_checks.cpp
  src/scene_value_checks.cpp
  src/task_checks.cpp
  src/task_state_checks.cpp
  src/element_tree_reporter.cpp
  src/term_relation_checks.cpp
  src/config_checks.cpp
  src/config_traces.cpp
  src/start_tree_checks.cpp
  src/config_file.cpp
  src/check_command.cpp
  src/launch_trees.cpp
  src/behaviour_node.cpp
  src/processors/sequence.cpp
  src/processors/sequence_star.cpp
  src/processors/selector.cpp
  src/processors/selector_star.cpp
  src/processors/parallel_ff.cpp
  src/processors/parallel_fs.cpp
  src/processors/retry_on_fail.cpp
  src/processors/no_fail.cpp
  src/processors/make_processor.cpp
  src/child_binding.cpp
  src/skill_node.cpp
  src/executor.cpp)
add_library(ezskiros::runtime ALIAS ezskiros_runtime)
target_include_directories(ezskiros_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ezskiros_runtime PUBLIC ezskiros_ontology ezskiros::dsl PRIVATE LibXml2::LibXml2 nlohmann_json::nlohmann_json yaml-cpp)
ezskiros_warnings(ezskiros_runtime)
