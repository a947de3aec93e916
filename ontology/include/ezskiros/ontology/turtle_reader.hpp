// Turtle and its family (TriG, N-Triples, N-Quads) into triples, with serd. SkiROS2 scenes are Turtle;
// ontologies may be any of them.
#pragma once

#include <string>

#include "ezskiros/ontology/rdf_format.hpp"
#include "ezskiros/ontology/rdf_graph.hpp"

namespace ezs::ontology {

/// Reads `path`. Throws InputError (file:line) on a syntax error or an undeclared prefix.
RdfGraph read_turtle(const std::string& path);

/// Same, from text in memory; `name` is used in messages and as the base IRI.
RdfGraph read_turtle_text(const std::string& text, const std::string& name);

/// `format` is turtle, trig, n_triples or n_quads; statements in named graphs are counted, not kept (the
/// default graph is the ontology). An empty `base_iri` means file_base_iri(name).
RdfGraph read_turtle_family_text(const std::string& text, const std::string& name, RdfFormat format,
                                 const std::string& base_iri);

}  // namespace ezs::ontology
