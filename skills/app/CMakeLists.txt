# `ezskiros`: the project's launcher with the skill library built in (gen, check, run, demo).
add_executable(ezskiros main.cpp)
target_link_libraries(ezskiros PRIVATE ezskiros_codegen ezskiros_runtime ezskiros_library)
if(EZS_BUILD_SIM)
  target_link_libraries(ezskiros PRIVATE ezskiros_library_sim)
  target_compile_definitions(ezskiros PRIVATE EZS_WITH_SIM)
endif()
if(EZS_HAVE_VIEWER)
  target_link_libraries(ezskiros PRIVATE ezskiros_viewer)
  target_compile_definitions(ezskiros PRIVATE EZS_WITH_VIEWER)
endif()
# The ontology loaded at launch unless --ontology says otherwise: installed next to the binary's share dir.
target_compile_definitions(ezskiros PRIVATE
  EZS_DEFAULT_ONTOLOGY="$<IF:$<BOOL:${EZS_INSTALLED_ONTOLOGY}>,${CMAKE_INSTALL_FULL_DATADIR}/ezskiros/ezskiros.ttl,${PROJECT_SOURCE_DIR}/ontologies/ezskiros.ttl>")
ezskiros_warnings(ezskiros)
install(TARGETS ezskiros RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/ontologies/ezskiros.ttl DESTINATION ${CMAKE_INSTALL_DATADIR}/ezskiros)
