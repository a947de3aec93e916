# `ezskiros`: the project's launcher with the skill library built in (gen, check, run, demo).
add_executable(ezskiros main.cpp)
target_link_libraries(ezskiros PRIVATE ezskiros_ontology)
ezskiros_warnings(ezskiros)
install(TARGETS ezskiros RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
