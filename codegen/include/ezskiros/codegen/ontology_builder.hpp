// Interprets the triples of a set of files as an OntologyModel. What it does not model (restrictions,
// intersections, complements, annotations) is skipped without failing.
#pragma once

#include <vector>

#include "ezskiros/codegen/diagnostics.hpp"
#include "ezskiros/codegen/ontology_model.hpp"
#include "ezskiros/codegen/rdf_graph.hpp"

namespace ezs::codegen {

/// Throws InputError for a cycle in rdfs:subClassOf; warns (and treats as a class) for an undeclared class
/// named in subClassOf, domain or range.
OntologyModel build_model(const std::vector<RdfGraph>& graphs, Diagnostics& diag);

}  // namespace ezs::codegen
