// C++ spellings for ontology names: one namespace per prefix, the local name as the identifier. Keywords,
// characters C++ does not allow and clashes are renamed deterministically, and every renaming is reported.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "ezskiros/ontology/ontology_model.hpp"

namespace ezs::codegen {

struct CppName {
  std::string ns;    // the prefix, as a C++ namespace name
  std::string name;  // the identifier inside it
};

struct CppNames {
  std::map<std::string, CppName> classes;      // class IRI -> its C++ name
  std::map<std::string, CppName> properties;   // property IRI -> its C++ name (an IRI may be both: punning)
  std::map<std::string, std::string> members;  // property IRI -> its member name on parameters
  std::vector<std::string> renamings;          // human-readable, deterministic order
};

/// A valid C++ identifier for `raw` that means nothing else in a generated header: characters C++ does not
/// allow become '_'; keywords, macros of GNU mode and of the header's includes, and the names the generated
/// code and the DSL use get a trailing '_'; the generated code's own prefixes (ezs_, report_) get a leading
/// 'x'. Every result is a valid class, property or member name.
std::string cpp_identifier(const std::string& raw);

/// The same for a namespace at global scope: also never `main`, a name the C library declares globally, or
/// one starting with '_'.
std::string cpp_namespace_name(const std::string& raw);

CppNames assign_cpp_names(const ontology::OntologyModel& model);

}  // namespace ezs::codegen
