find_package(doctest REQUIRED)
include(doctest)
include(EzskirosTesting)

# Where the real SkiROS2 files are, if this checkout sits next to them (tests that need them skip otherwise).
get_filename_component(EZS_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared/skiros2 ABSOLUTE)

add_library(ezs_doctest_main STATIC doctest_main.cpp)
target_link_libraries(ezs_doctest_main PUBLIC doctest::doctest)

add_subdirectory(ontology)
add_subdirectory(codegen)

# find_package(ezskiros) from an installed tree gives ezskiros::dsl, the generator and ezskiros_add_ontology().
add_test(NAME package.find_package_consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/package
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/package_work -DONTOLOGY=${PROJECT_SOURCE_DIR}/ontologies/ezskiros.ttl
          -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run.cmake)
add_subdirectory(dsl)
add_subdirectory(docs)
add_subdirectory(runtime)
add_subdirectory(port)
add_subdirectory(app)
if(EZS_BUILD_SIM)
  add_subdirectory(sim)
  add_subdirectory(e2e)
endif()
add_subdirectory(bad_inputs)
if(EZS_HAVE_VIEWER)
  add_subdirectory(viewer)
endif()

# Every doctest case runs under ctest: no name with a ';' (tests/format/CheckTestNames.cmake).
add_test(NAME format.test_case_names COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
         -P ${CMAKE_CURRENT_SOURCE_DIR}/format/CheckTestNames.cmake)
set_tests_properties(format.test_case_names PROPERTIES LABELS format)

# The sources follow .clang-format (tests/format/CheckFormat.cmake).
find_program(EZS_CLANG_FORMAT clang-format)
if(EZS_CLANG_FORMAT)
  add_test(NAME format.clang_format
    COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DCLANG_FORMAT=${EZS_CLANG_FORMAT}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/format/CheckFormat.cmake)
  set_tests_properties(format.clang_format PROPERTIES LABELS format)
else()
  message(WARNING "clang-format not found: the format check does not run (scripts/install-deps.sh installs it)")
endif()
