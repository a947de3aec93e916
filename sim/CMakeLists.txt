# The simulated workcell (ODE, double precision) and the ODE collision checker the planner uses.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
add_library(ezskiros_sim STATIC src/ode_geometry.cpp src/ode_collision_checker.cpp src/scene_overlaps.cpp src/sim_world.cpp src/tool_clearance.cpp)
add_library(ezskiros::sim ALIAS ezskiros_sim)
target_include_directories(ezskiros_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ezskiros_sim PUBLIC ezskiros_planner PkgConfig::ODE)
target_compile_definitions(ezskiros_sim PUBLIC EZS_ARM_URDF="${CMAKE_CURRENT_SOURCE_DIR}/data/ezs_ur5.urdf")
ezskiros_warnings(ezskiros_sim)
