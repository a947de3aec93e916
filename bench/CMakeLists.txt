# Benchmarks: not part of the test suite's pass/fail, but smoke-tested so they cannot silently break.
find_package(benchmark REQUIRED)
add_executable(bench_launch launch/bench_launch.cpp)
target_link_libraries(bench_launch PRIVATE ezskiros_runtime ezskiros_library benchmark::benchmark)
target_compile_definitions(bench_launch PRIVATE
  EZS_DEMO_DIR="${PROJECT_SOURCE_DIR}/skills/app/demo"
  EZS_PROJECT_ONTOLOGY="${PROJECT_SOURCE_DIR}/ontologies/ezskiros.ttl"
  EZS_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared/skiros2")
ezskiros_warnings(bench_launch)
if(EZS_BUILD_TESTS)
  # The compile-time benchmarks at toy sizes (label compile: they run the compilers, like the compile tests).
  add_test(NAME bench.compile.smoke COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/compile/smoke.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(bench.compile.smoke PROPERTIES LABELS compile
    PASS_REGULAR_EXPRESSION "synthetic N=100 K=3 M=4: compiles.*tree_3_children +clang[+][+].*skill_library +clang[+][+].*unconstrained +compiles +compiles")
  add_test(NAME bench.launch.smoke COMMAND bench_launch --benchmark_filter=/100/ --benchmark_min_time=0.01)
endif()

if(EZS_BUILD_SIM)
  add_executable(bench_planning planning/bench_planning.cpp)
  target_link_libraries(bench_planning PRIVATE ezskiros_sim)
  target_compile_definitions(bench_planning PRIVATE EZS_ARM7_URDF="${PROJECT_SOURCE_DIR}/tests/sim/data/ezs_arm7.urdf"
    EZS_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/../shared/robots")
  ezskiros_warnings(bench_planning)
  if(EZS_BUILD_TESTS)
    add_test(NAME bench.planning.smoke COMMAND bench_planning 3)
  endif()
endif()
