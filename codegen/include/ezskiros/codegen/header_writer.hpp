// Writes the C++ header of an ontology set (docs/architecture.md#public-surface): classes as empty structs whose
// (virtual) inheritance mirrors rdfs:subClassOf, properties as types with constexpr traits, and the member surface that
// lets a parameter write `Gripper.at(StartPose)`. Same model, same bytes.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "ezskiros/codegen/cpp_names.hpp"
#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/ontology/ontology_model.hpp"

namespace ezs::codegen {

struct HeaderOptions {
  std::string set_name = "ontology";     // names the set (ezs_gen_<set_name>) and, by convention, the header
  std::string outer_namespace;           // optional: wraps every prefix namespace (sets with clashing prefixes)
  std::vector<std::string> input_names;  // shown in the banner (file names only, for reproducible output)
};

std::string write_header(const ontology::OntologyModel& model, const CppNames& names, const HeaderOptions& options,
                         ontology::Diagnostics& diag);

/// Each canonical class's direct super-classes as the header writes them: the canonical parents of its
/// owl:equivalentClass group, itself left out. A class with several is a join (ezs::set_joins).
std::map<std::string, std::set<std::string>> group_parents(const ontology::OntologyModel& model);

/// The digest header (<ezskiros/onto/NAME_digest.hpp>): every entity's typing, for the launcher's drift check.
std::string write_digest(const ontology::OntologyModel& model, const HeaderOptions& options);

}  // namespace ezs::codegen
