# A user's project: find_package(ezskiros) from an installed prefix, generate an ontology, compile against it.
cmake_minimum_required(VERSION 3.22)
project(ezskiros_consumer LANGUAGES CXX)
find_package(ezskiros REQUIRED)
ezskiros_add_ontology(consumer_onto NAME skiros OWL ${EZS_ONTOLOGY})
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE consumer_onto ezskiros::dsl)
