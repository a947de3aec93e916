# A doctest case whose name has a ';' never runs under ctest: doctest_discover_tests registers the name as a
# CMake list, cut at the ';', and the cut name selects no case, so the test passes having run nothing.
#   cmake -DROOT=<source dir> -P CheckTestNames.cmake
file(GLOB_RECURSE sources ${ROOT}/tests/*.cpp)
set(bad)
foreach(f IN LISTS sources)
  file(STRINGS ${f} lines REGEX "TEST_CASE\\(\"[^\"]*\\;")
  foreach(line IN LISTS lines)
    file(RELATIVE_PATH rel ${ROOT} ${f})
    list(APPEND bad "${rel}: ${line}")
  endforeach()
endforeach()
if(bad)
  list(JOIN bad "\n  " listing)
  message(FATAL_ERROR "test case names with ';' (ctest would run nothing for them; use ','):\n  ${listing}")
endif()
message(STATUS "no test case name has a ';'")
