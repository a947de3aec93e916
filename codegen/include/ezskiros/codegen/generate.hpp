// Generating an ontology set's header and digest: what `ezskiros gen` and `ezskiros-gen` run (their command
// line is skills/app's). Exit codes as in skills/app/include/ezskiros/app/exit_codes.hpp.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace ezs::codegen {

struct GenOptions {
  std::vector<std::string> files;        // OWL RDF/XML or Turtle
  std::vector<std::string> search_path;  // where owl:imports are looked for
  std::string out_dir;
  std::string name;  // DIR/NAME.hpp and NAME_digest.hpp; defaults to the first file's stem
  bool name_given = false;
  std::string outer_namespace;  // wraps every prefix namespace (sets with clashing prefixes)
  bool quiet = false;
};

/// Fills the default name; returns what is wrong with the options (a usage error), or "".
std::string check_gen_options(GenOptions& options);

/// --name becomes a file name and a C++ namespace suffix: a name, never a path.
bool is_set_name(const std::string& name);

/// Writes the header and the digest. Returns 0 (written), 2 (unusable input, nothing written) or 3 (the
/// header was replaced but not the digest); errors and warnings go to `err`.
int generate(const GenOptions& options, std::ostream& out, std::ostream& err);

}  // namespace ezs::codegen
