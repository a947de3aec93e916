# The project's own ontology, generated into <ezskiros/onto/skiros.hpp> for the skill library and tests.
ezskiros_add_ontology(ezskiros_onto NAME skiros OWL ${CMAKE_CURRENT_SOURCE_DIR}/ezskiros.ttl)
add_library(ezskiros::onto ALIAS ezskiros_onto)
