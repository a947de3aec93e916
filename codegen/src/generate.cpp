#include "ezskiros/codegen/generate.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <map>
#include <vector>

#include "ezskiros/codegen/cpp_names.hpp"
#include "ezskiros/codegen/cpp_text.hpp"
#include "ezskiros/codegen/header_writer.hpp"
#include "ezskiros/ontology/atomic_file.hpp"
#include "ezskiros/ontology/limits.hpp"
#include "ezskiros/ontology/ontology_loader.hpp"

namespace ezs::codegen {

using ontology::Diagnostics;
using ontology::InputError;
using ontology::load_ontology;
using ontology::LoadOptions;
using ontology::OntologyModel;
using ontology::PendingWrite;
namespace limits = ontology::limits;

namespace fs = std::filesystem;

namespace {

constexpr const char* kUsage =
    "usage: ezskiros gen --owl FILE... --out DIR [--name NAME] [--namespace NS] [--search-path DIR]... [--quiet]\n"
    "  Generates DIR/NAME.hpp (NAME defaults to the first file's name) from OWL RDF/XML or Turtle files and\n"
    "  the ontologies they import (found among the files given or on the search path).\n"
    "  Exit 0: written; 1: usage error; 2: unusable input or unwritable output (nothing written); 3: the header\n"
    "  was replaced but its digest could not be (the pair does not compile until regenerated).\n";

/// The longest rdfs:subClassOf chain, over canonical classes (iteratively: no recursion per level).
std::size_t subclass_depth(const OntologyModel& model) {
  std::map<std::string, std::size_t> depth;  // canonical class -> its depth (roots: 1)
  std::map<std::string, std::size_t> waiting;
  std::map<std::string, std::vector<std::string>> children;
  for (const auto& [iri, c] : model.classes) {
    const std::string& self = model.canonical(iri);
    waiting.try_emplace(self, 0);
    for (const auto& p : c.parents)
      if (const std::string& cp = model.canonical(p); cp != self) {
        children[cp].push_back(self);
        ++waiting[self];
      }
  }
  std::vector<std::string> ready;
  for (const auto& [c, n] : waiting)
    if (n == 0) ready.push_back(c);
  for (const auto& c : ready) depth[c] = 1;
  std::size_t deepest = ready.empty() ? 0 : 1;
  while (!ready.empty()) {
    const std::string c = ready.back();
    ready.pop_back();
    for (const auto& child : children[c]) {
      depth[child] = std::max(depth[child], depth[c] + 1);
      deepest = std::max(deepest, depth[child]);
      if (--waiting[child] == 0) ready.push_back(child);
    }
  }
  return deepest;
}

/// What a header can hold and still compile in reasonable time (docs/hardening.md, "Limits").
void check_generation_limits(const OntologyModel& model, const std::string& first_file) {
  const std::size_t entities = model.classes.size() + model.properties.size();
  if (entities > limits::generated_entities)
    throw InputError({first_file, 0}, "the ontology has " + std::to_string(entities) +
                                          " classes and properties, too many for one header; " +
                                          limits::limit_text(limits::generated_entities));
  if (const std::size_t d = subclass_depth(model); d > limits::subclass_depth)
    throw InputError({first_file, 0}, "an rdfs:subClassOf chain " + std::to_string(d) + " classes deep; " +
                                          limits::limit_text(limits::subclass_depth));
}

/// --name becomes a file name and a C++ namespace suffix: a name, never a path.
bool is_set_name(const std::string& name) {
  if (name.empty() || name.size() > 128) return false;
  for (const unsigned char c : name)
    if (std::isalnum(c) == 0 && c != '_' && c != '-') return false;
  return std::isalpha(static_cast<unsigned char>(name[0])) != 0 || name[0] == '_';
}

}  // namespace

int generator_main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  LoadOptions load;
  std::string out_dir, name, outer;
  bool quiet = false, named = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const char* flag) -> const std::string* {
      if (i + 1 >= args.size() || args[i + 1].rfind("--", 0) == 0) {
        err << "ezskiros gen: " << flag << " needs a value\n" << kUsage;
        return nullptr;
      }
      return &args[++i];
    };
    if (a == "--owl") {
      while (i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0) load.files.push_back(args[++i]);
    } else if (a == "--out") {
      const auto* v = value("--out");
      if (v == nullptr) return 1;
      out_dir = *v;
    } else if (a == "--name") {
      const auto* v = value("--name");
      if (v == nullptr) return 1;
      name = *v;
      named = true;
    } else if (a == "--namespace") {
      const auto* v = value("--namespace");
      if (v == nullptr) return 1;
      outer = *v;
    } else if (a == "--search-path") {
      const auto* v = value("--search-path");
      if (v == nullptr) return 1;
      load.search_path.push_back(*v);
    } else if (a == "--quiet") {
      quiet = true;
    } else if (a == "--help" || a == "-h") {
      out << kUsage;
      return 0;
    } else {
      err << "ezskiros gen: unknown argument '" << a << "'\n" << kUsage;
      return 1;
    }
  }
  if (load.files.empty() || out_dir.empty()) {
    err << "ezskiros gen: --owl and --out are required\n" << kUsage;
    return 1;
  }
  if (!named) name = fs::path(load.files.front()).stem().string();
  if (!is_set_name(name)) {
    err << "ezskiros gen: " << (named ? "--name" : "the header's name (from the first file; give --name)") << " '"
        << name << "' is not a name: use letters, digits, '_' and '-', starting with a letter or '_'\n";
    return 1;
  }
  if (!outer.empty() && cpp_identifier(outer) != outer) {
    err << "ezskiros gen: --namespace '" << outer << "' is not a C++ identifier\n";
    return 1;
  }

  Diagnostics diag;
  try {
    const OntologyModel model = load_ontology(load, diag);
    check_generation_limits(model, load.files.front());
    const CppNames names = assign_cpp_names(model);
    HeaderOptions options;
    options.set_name = name;
    options.outer_namespace = outer;
    for (const auto& f : load.files) options.input_names.push_back(fs::path(f).filename().string());
    const std::string header = write_header(model, names, options, diag);
    for (const auto& w : diag.warnings()) err << w << "\n";
    if (!quiet)
      for (const auto& r : names.renamings) err << "ezskiros gen: renamed " << cpp_comment_text(r) << "\n";
    fs::create_directories(out_dir);
    const fs::path target = fs::path(out_dir) / (name + ".hpp");
    // Both files are written in full before either replaces its predecessor; the digest includes the header
    // and static_asserts that their fingerprints match, so a pair torn by a crash between the renames fails
    // to compile with a message saying so instead of checking against the wrong ontology.
    PendingWrite header_file(target.string(), header, "the header");
    PendingWrite digest_file((fs::path(out_dir) / (name + "_digest.hpp")).string(), write_digest(model, options),
                             "the digest header");
    header_file.commit();
    try {
      digest_file.commit();
    } catch (const InputError& e) {
      err << e.what() << "\nezskiros gen: " << target.string()
          << " was replaced but its digest was not: regenerate before building\n";
      return 3;
    }
    if (!quiet)
      out << "ezskiros gen: wrote " << target.string() << " (" << model.classes.size() << " classes, "
          << model.properties.size() << " properties)\n";
    return 0;
  } catch (const InputError& e) {
    for (const auto& w : diag.warnings()) err << w << "\n";
    err << e.what() << "\n";
    return 2;
  } catch (const fs::filesystem_error& e) {
    err << "ezskiros gen: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace ezs::codegen
