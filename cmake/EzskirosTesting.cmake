# Helpers for the test suite.

# The compilers every compile-time test runs under: the build's compiler plus g++ and clang++ when present.
set(EZS_TEST_COMPILERS "")
foreach(candidate g++ clang++)
  find_program(EZS_${candidate}_PATH NAMES ${candidate})
  if(EZS_${candidate}_PATH)
    list(APPEND EZS_TEST_COMPILERS ${EZS_${candidate}_PATH})
  endif()
endforeach()

# ezskiros_compile_test(NAME <n> SOURCE <file> EXPECT pass|fail [LINK] [PATTERNS <regex>...] [INCLUDES <dir>...]
#                       [DEPENDS <target>...] [DEFINES <d>...])
# One ctest test per compiler: tests/compile/<n>.<compiler>.
function(ezskiros_compile_test)
  cmake_parse_arguments(ARG "LINK" "NAME;SOURCE;EXPECT" "PATTERNS;INCLUDES;DEPENDS;DEFINES" ${ARGN})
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
        $<$<BOOL:${ARG_LINK}>:-DLINK_TO=${CMAKE_CURRENT_BINARY_DIR}/${ARG_NAME}.${cname}.out>
        -P ${PROJECT_SOURCE_DIR}/cmake/CompileCheck.cmake)
    set_tests_properties(${test_name} PROPERTIES LABELS compile)
  endforeach()
endfunction()

find_program(EZS_CLANGD_PATH NAMES clangd clangd-14)
# What an editor shows (EXPECT-CLANGD-EDITOR) is read over the language server protocol by a Node.js script.
find_program(EZS_NODE_PATH NAMES node nodejs)

# ezskiros_compile_fail_test(SOURCE <file> INCLUDES <dir>... [DEPENDS ...])
# ctest tests compile_fail.<name>.{gcc,clang,clangd}: see cmake/CompileFail.cmake for the expectations format.
function(ezskiros_compile_fail_test)
  cmake_parse_arguments(ARG "" "SOURCE" "INCLUDES" ${ARGN})
  get_filename_component(src ${ARG_SOURCE} ABSOLUTE)
  get_filename_component(name ${ARG_SOURCE} NAME_WE)
  set(tools "")
  if(EZS_g++_PATH)
    list(APPEND tools "gcc=${EZS_g++_PATH}")
  endif()
  if(EZS_clang++_PATH)
    list(APPEND tools "clang=${EZS_clang++_PATH}")
  endif()
  if(EZS_CLANGD_PATH)
    list(APPEND tools "clangd=${EZS_CLANGD_PATH}")
  endif()
  foreach(entry IN LISTS tools)
    string(REGEX MATCH "^([a-z]+)=(.*)$" unused "${entry}")
    set(kind ${CMAKE_MATCH_1})
    set(tool ${CMAKE_MATCH_2})
    add_test(NAME compile_fail.${name}.${kind}
      COMMAND ${CMAKE_COMMAND} -DTOOL=${tool} -DKIND=${kind} -DSOURCE=${src} "-DINCLUDES=${ARG_INCLUDES}" -DNODE=${EZS_NODE_PATH}
              -DWORK=${CMAKE_CURRENT_BINARY_DIR}/clangd_work/${name} -P ${PROJECT_SOURCE_DIR}/cmake/CompileFail.cmake)
    set_tests_properties(compile_fail.${name}.${kind} PROPERTIES LABELS compile_fail)
  endforeach()
endfunction()
