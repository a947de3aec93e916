// SkiROS2 prefixes: the last segment of a namespace IRI, lower-cased, without its file extension
// (http://rvmi.aau.dk/ontologies/skiros.owl# -> skiros). Two namespaces that would get the same prefix are
// told apart deterministically and the second is reported.
#pragma once

#include <string>

#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/ontology/ontology_model.hpp"

namespace ezs::ontology {

/// The prefix SkiROS2 derives for a namespace IRI.
std::string derive_prefix(const std::string& namespace_iri);

/// Fills model.prefixes for every namespace the model's entities use.
void assign_prefixes(OntologyModel& model, Diagnostics& diag);

}  // namespace ezs::ontology
