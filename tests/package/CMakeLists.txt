# A user's project: find_package(ezskiros) from an installed prefix, generate an ontology, compile against it.
cmake_minimum_required(VERSION 3.22)
project(ezskiros_consumer LANGUAGES CXX)
find_package(ezskiros REQUIRED)
ezskiros_add_ontology(consumer_onto NAME skiros OWL ${EZS_ONTOLOGY})
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE consumer_onto ezskiros::dsl)

# PRECOMPILE_HEADER: the generated header is precompiled and included first in every source of a target that
# links it; consumer_pch.cpp does not include it, so it compiles only with the precompiled header in use.
ezskiros_add_ontology(consumer_onto_pch NAME skiros OWL ${EZS_ONTOLOGY} PRECOMPILE_HEADER)
add_executable(consumer_pch consumer_pch.cpp)
target_link_libraries(consumer_pch PRIVATE consumer_onto_pch)
