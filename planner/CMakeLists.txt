# Kinematics (Eigen, URDF via urdfdom, collision meshes via Assimp, their convex hulls via Qhull), OMPL planning in
# joint space, time parameterisation. Eigen stays in these few .cpp files (docs/architecture.md#parts): its decompositions cost seconds of compile time per translation unit.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(ompl REQUIRED)
find_package(urdfdom REQUIRED)
find_package(LibXml2 REQUIRED)
find_package(assimp REQUIRED)
find_package(Qhull REQUIRED)
find_package(Boost REQUIRED COMPONENTS serialization filesystem system)
add_library(ezskiros_planner STATIC src/arm_model.cpp src/convex_hull.cpp src/urdf_as_written.cpp src/mesh_loader.cpp src/urdf_lines.cpp src/urdf_resources.cpp src/urdf_values.cpp src/trajectory.cpp src/motion_planner.cpp src/goal_configurations.cpp src/srdf.cpp src/self_collisions.cpp)
add_library(ezskiros::planner ALIAS ezskiros_planner)
target_include_directories(ezskiros_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# OMPL 1.5's package gives variables, not targets.
target_include_directories(ezskiros_planner SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(ezskiros_planner PUBLIC Eigen3::Eigen PRIVATE ezskiros_ontology ${OMPL_LIBRARIES} urdfdom::urdfdom_model LibXml2::LibXml2 assimp::assimp Qhull::qhull_r Boost::serialization Boost::filesystem Boost::system)
ezskiros_warnings(ezskiros_planner)
