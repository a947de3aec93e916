cmake_minimum_required(VERSION 3.22)
project(ezskiros VERSION 0.1.0 LANGUAGES CXX)

# Skeleton of docs/architecture.md#parts. The DSL (include/) is header-only and needs only the standard library and
# Boost.Hana; everything that links something lives in its own directory behind an option.
option(EZS_BUILD_SIM "Build the simulation and planner (ODE, OMPL, Eigen, urdfdom)" ON)
option(EZS_BUILD_TESTS "Build the test suite" ON)
option(EZS_BUILD_BENCH "Build the benchmarks" OFF)
option(EZS_BUILD_VIEWER "Build the replay viewer (needs node and npm at build time, for three.js)" ON)
option(EZS_BUILD_FUZZ "Build the libFuzzer targets (clang++; instruments everything for coverage)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
if(EZS_BUILD_FUZZ)
  # Coverage instrumentation for the fuzzers, and the sanitizers they run under, on every target.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
include(EzskirosWarnings)
include(GNUInstallDirs)

# The header-only DSL.
add_library(ezskiros_dsl INTERFACE)
add_library(ezskiros::dsl ALIAS ezskiros_dsl)
target_include_directories(ezskiros_dsl INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(ezskiros_dsl INTERFACE cxx_std_20)
set_target_properties(ezskiros_dsl PROPERTIES EXPORT_NAME dsl)

add_subdirectory(ontology)
add_subdirectory(codegen)
if(EZS_BUILD_SIM)
  add_subdirectory(planner)
  add_subdirectory(sim)
endif()
add_subdirectory(viewer)
# The command layer comes before the ontologies: it defines ezskiros-gen, which generates them.
add_subdirectory(skills/app)
include(EzskirosOntology)
add_subdirectory(ontologies)
add_subdirectory(skills)

if(EZS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(EZS_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(EZS_BUILD_BENCH OR EZS_BUILD_TESTS)
  add_subdirectory(bench)
endif()

# Installable package: find_package(ezskiros) gives ezskiros::dsl, ezskiros::gen and ezskiros_add_ontology().
include(CMakePackageConfigHelpers)
install(DIRECTORY include/ezskiros DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS ezskiros_dsl EXPORT ezskirosTargets)
install(TARGETS ezskiros-gen EXPORT ezskirosTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT ezskirosTargets NAMESPACE ezskiros:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ezskiros)
configure_package_config_file(cmake/ezskirosConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/ezskirosConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ezskiros)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ezskirosConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/ezskirosConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/ezskirosConfigVersion.cmake
  cmake/EzskirosOntology.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ezskiros)
