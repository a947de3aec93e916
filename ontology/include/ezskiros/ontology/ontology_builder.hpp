// Interprets the triples of a set of files as an OntologyModel. What it does not model (restrictions,
// intersections, complements, annotations) is skipped without failing.
#pragma once

#include <vector>

#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/ontology/ontology_model.hpp"
#include "ezskiros/ontology/rdf_graph.hpp"

namespace ezs::ontology {

/// Throws InputError for a cycle in rdfs:subClassOf; warns (and treats as a class) for an undeclared class
/// named in subClassOf, domain or range.
OntologyModel build_model(const std::vector<RdfGraph>& graphs, Diagnostics& diag);

}  // namespace ezs::ontology
