# The skill library: descriptions (header-only, checked at compile time) over the project ontology, and, with
# the simulation, the primitives' implementations and the `run`/`demo` sessions.
add_library(ezskiros_library INTERFACE)
add_library(ezskiros::library ALIAS ezskiros_library)
target_include_directories(ezskiros_library INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ezskiros_library INTERFACE ezskiros::dsl ezskiros_onto)

# The world-model utilities' implementations: no simulation needed.
add_library(ezskiros_library_wm STATIC src/world_model_primitives.cpp)
target_link_libraries(ezskiros_library_wm PUBLIC ezskiros_library ezskiros_runtime)
ezskiros_warnings(ezskiros_library_wm)

if(EZS_BUILD_SIM)
  add_library(ezskiros_library_sim STATIC src/sim_environment.cpp src/primitives.cpp src/recorder.cpp src/record_scene.cpp src/reach_checks.cpp src/robot_options.cpp src/run_session.cpp src/stop_on_signal.cpp)
  target_link_libraries(ezskiros_library_sim PUBLIC ezskiros_library ezskiros_library_wm ezskiros_runtime ezskiros_sim)
  target_compile_definitions(ezskiros_library_sim PUBLIC EZS_DEMO_DIR="${PROJECT_SOURCE_DIR}/skills/app/demo")
  find_package(nlohmann_json REQUIRED)
  target_link_libraries(ezskiros_library_sim PRIVATE nlohmann_json::nlohmann_json)
  ezskiros_warnings(ezskiros_library_sim)
endif()
