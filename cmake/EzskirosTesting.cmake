# Helpers for the test suite.

# The compilers every compile-time test runs under: the build's compiler plus g++ and clang++ when present.
set(EZS_TEST_COMPILERS "")
foreach(candidate g++ clang++)
  find_program(EZS_${candidate}_PATH NAMES ${candidate})
  if(EZS_${candidate}_PATH)
    list(APPEND EZS_TEST_COMPILERS ${EZS_${candidate}_PATH})
  endif()
endforeach()

# ezskiros_compile_test(NAME <n> SOURCE <file> EXPECT pass|fail [PATTERNS <regex>...] [INCLUDES <dir>...]
#                       [DEPENDS <target>...] [DEFINES <d>...])
# One ctest test per compiler: tests/compile/<n>.<compiler>.
function(ezskiros_compile_test)
  cmake_parse_arguments(ARG "" "NAME;SOURCE;EXPECT" "PATTERNS;INCLUDES;DEPENDS;DEFINES" ${ARGN})
  get_filename_component(src ${ARG_SOURCE} ABSOLUTE)
  foreach(compiler IN LISTS EZS_TEST_COMPILERS)
    get_filename_component(cname ${compiler} NAME)
    set(test_name compile.${ARG_NAME}.${cname})
    # Patterns go through a file: regexes with ';' or quotes survive no command line.
    set(pattern_file ${CMAKE_CURRENT_BINARY_DIR}/compile_patterns/${ARG_NAME}.cmake)

    file(WRITE ${pattern_file} "set(PATTERNS \"\")\n")
    foreach(p IN LISTS ARG_PATTERNS)
      string(REPLACE "\\" "\\\\" p_esc "${p}")
      string(REPLACE "\"" "\\\"" p_esc "${p_esc}")
      file(APPEND ${pattern_file} "list(APPEND PATTERNS \"${p_esc}\")\n")
    endforeach()
    add_test(NAME ${test_name}
      COMMAND ${CMAKE_COMMAND}
        -DCOMPILER=${compiler} -DSOURCE=${src} -DEXPECT=${ARG_EXPECT}
        "-DINCLUDES=${ARG_INCLUDES}" "-DDEFINES=${ARG_DEFINES}" -DPATTERN_FILE=${pattern_file}
        -P ${PROJECT_SOURCE_DIR}/cmake/CompileCheck.cmake)
    set_tests_properties(${test_name} PROPERTIES LABELS compile)
  endforeach()
endfunction()
