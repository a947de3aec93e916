// Loads a set of ontology files (any syntax rdf_file.hpp reads) and the files their
// owl:imports name, found among the files given or on a search path, into one OntologyModel.
#pragma once

#include <string>
#include <vector>

#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/ontology/ontology_model.hpp"
#include "ezskiros/ontology/rdf_file.hpp"
#include "ezskiros/ontology/rdf_graph.hpp"

namespace ezs::ontology {

struct LoadOptions {
  std::vector<std::string> files;
  std::vector<std::string> search_path;  // directories searched for an import's file name
};

/// All files and their imports, in a deterministic order (the given order, then imports as met).
std::vector<RdfGraph> load_graphs(const LoadOptions& options, Diagnostics& diag);

/// load_graphs + build_model.
OntologyModel load_ontology(const LoadOptions& options, Diagnostics& diag);

}  // namespace ezs::ontology
