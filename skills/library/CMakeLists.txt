# The skill library: descriptions (header-only, checked at compile time) over the project ontology.
add_library(ezskiros_library INTERFACE)
add_library(ezskiros::library ALIAS ezskiros_library)
target_include_directories(ezskiros_library INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ezskiros_library INTERFACE ezskiros::dsl ezskiros_onto)
