# The DSL: compile-fail tests (diagnostic text asserted under g++, clang++ and clangd, each with a clean twin),
# and run-time tests of the trace and the rules.
get_target_property(onto_header ezskiros_onto EZS_GENERATED_HEADER)
get_filename_component(onto_include ${onto_header} DIRECTORY)
get_filename_component(onto_include ${onto_include}/../.. ABSOLUTE)
set(EZS_DSL_TEST_INCLUDES ${PROJECT_SOURCE_DIR}/include ${onto_include})

file(GLOB compile_fail_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/*.cpp)
foreach(src IN LISTS compile_fail_sources)
  ezskiros_compile_fail_test(SOURCE ${src} INCLUDES ${EZS_DSL_TEST_INCLUDES})
endforeach()
