// Turtle into triples, with serd. SkiROS2 scenes are Turtle; ontologies may be too.
#pragma once

#include <string>

#include "ezskiros/ontology/rdf_graph.hpp"

namespace ezs::ontology {

/// Reads `path`. Throws InputError (file:line) on a syntax error or an undeclared prefix.
RdfGraph read_turtle(const std::string& path);

/// Same, from text in memory; `name` is used in messages and as the base IRI.
RdfGraph read_turtle_text(const std::string& text, const std::string& name);

}  // namespace ezs::ontology
