# The one command layer (CLI11): every command's options, usage text and exit codes (exit_codes.hpp), for
# `ezskiros`, `ezskiros-gen` and users' launchers. Each group of commands is its own library, so a program
# links only what its commands need: a launcher (check, run) neither the header writer nor the viewer.
find_package(CLI11 REQUIRED CONFIG)

add_library(ezskiros_command_line STATIC src/command_line.cpp)
target_include_directories(ezskiros_command_line PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ezskiros_command_line PUBLIC CLI11::CLI11 PRIVATE ezskiros_ontology)
ezskiros_warnings(ezskiros_command_line)

add_library(ezskiros_gen_command STATIC src/gen_command.cpp)
target_link_libraries(ezskiros_gen_command PUBLIC ezskiros_command_line PRIVATE ezskiros_codegen)
ezskiros_warnings(ezskiros_gen_command)

# ezskiros-gen: defined before the ontologies it generates (ontologies/, tests), so it needs no skills.
add_executable(ezskiros-gen src/gen_main.cpp)
target_link_libraries(ezskiros-gen PRIVATE ezskiros_gen_command)
ezskiros_warnings(ezskiros-gen)
set_target_properties(ezskiros-gen PROPERTIES EXPORT_NAME ezskiros-gen)

# check and run (and demo): the launcher library. The ontology loaded at launch unless --ontology says
# otherwise is defined here once: the installed copy beside an installed executable (runtime::data_file), else
# the source tree's.
add_library(ezskiros_check_command STATIC src/check_command.cpp)
target_link_libraries(ezskiros_check_command PUBLIC ezskiros_command_line ezskiros_runtime ezskiros_library)
target_compile_definitions(ezskiros_check_command PRIVATE
  EZS_DEFAULT_ONTOLOGY="${PROJECT_SOURCE_DIR}/ontologies/ezskiros.ttl")
ezskiros_warnings(ezskiros_check_command)
if(EZS_BUILD_SIM)
  add_library(ezskiros_launcher STATIC src/run_commands.cpp)
  add_library(ezskiros::launcher ALIAS ezskiros_launcher)
  target_link_libraries(ezskiros_launcher PUBLIC ezskiros_check_command ezskiros_library_sim)
  ezskiros_warnings(ezskiros_launcher)
endif()

if(EZS_HAVE_VIEWER)
  add_library(ezskiros_view_commands STATIC src/view_commands.cpp)
  find_package(nlohmann_json REQUIRED)
  target_link_libraries(ezskiros_view_commands PUBLIC ezskiros_command_line PRIVATE ezskiros_viewer
                                               nlohmann_json::nlohmann_json)
  ezskiros_warnings(ezskiros_view_commands)
endif()

# `ezskiros`: the project's launcher with the skill library built in, and every command.
add_executable(ezskiros src/main.cpp)
target_link_libraries(ezskiros PRIVATE ezskiros_gen_command ezskiros_check_command)
if(EZS_BUILD_SIM)
  target_link_libraries(ezskiros PRIVATE ezskiros_launcher)
  target_compile_definitions(ezskiros PRIVATE EZS_WITH_SIM)
endif()
if(EZS_HAVE_VIEWER)
  target_link_libraries(ezskiros PRIVATE ezskiros_view_commands ezskiros_viewer)
  target_compile_definitions(ezskiros PRIVATE EZS_WITH_VIEWER)
endif()
ezskiros_warnings(ezskiros)
install(TARGETS ezskiros RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/ontologies/ezskiros.ttl DESTINATION ${CMAKE_INSTALL_DATADIR}/ezskiros)
if(EZS_BUILD_SIM)
  # What an installed `ezskiros demo` runs, found beside the executable (library::data_file).
  install(FILES ${PROJECT_SOURCE_DIR}/sim/data/ezs_ur5.urdf DESTINATION ${CMAKE_INSTALL_DATADIR}/ezskiros)
  install(FILES demo/workcell.turtle demo/pick_and_place.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/ezskiros/demo)
endif()
