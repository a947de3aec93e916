find_package(doctest REQUIRED)
include(doctest)
include(EzskirosTesting)

# Where the real SkiROS2 files are, if this checkout sits next to them (tests that need them skip otherwise).
get_filename_component(EZS_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared/skiros2 ABSOLUTE)

add_library(ezs_doctest_main STATIC doctest_main.cpp)
target_link_libraries(ezs_doctest_main PUBLIC doctest::doctest)

add_subdirectory(codegen)
