# Every ```cpp example in README.md and docs/ compiles, under each compiler.
add_executable(doc_examples doc_examples.cpp)
ezskiros_warnings(doc_examples)
file(GLOB doc_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
get_target_property(onto_header ezskiros_onto EZS_GENERATED_HEADER)
get_filename_component(onto_include ${onto_header} DIRECTORY)
get_filename_component(onto_include ${onto_include}/../.. ABSOLUTE)
foreach(compiler IN LISTS EZS_TEST_COMPILERS)
  get_filename_component(cname ${compiler} NAME)
  add_test(NAME docs.examples.${cname}
    COMMAND doc_examples ${compiler} ${CMAKE_CURRENT_BINARY_DIR}/examples_${cname}
            -I${PROJECT_SOURCE_DIR}/include -I${onto_include} -I${PROJECT_SOURCE_DIR}/skills/app/include
            -I${PROJECT_SOURCE_DIR}/skills/library/include -I${PROJECT_SOURCE_DIR}/skills/runtime/include
            -I${PROJECT_SOURCE_DIR}/ontology/include -- ${PROJECT_SOURCE_DIR}/README.md ${doc_files})
endforeach()

# Every launch-check code has its troubleshooting section.
add_test(NAME docs.every_code_has_a_troubleshooting_section
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckDiagnosticCodes.cmake)
