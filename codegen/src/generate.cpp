#include "ezskiros/codegen/generate.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <vector>

#include "ezskiros/codegen/cpp_names.hpp"
#include "ezskiros/codegen/cpp_text.hpp"
#include "ezskiros/codegen/header_writer.hpp"
#include "ezskiros/ontology/atomic_file.hpp"
#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/ontology/limits.hpp"
#include "ezskiros/ontology/ontology_loader.hpp"

namespace ezs::codegen {

using ontology::Diagnostics;
using ontology::InputError;
using ontology::load_ontology;
using ontology::LoadOptions;
using ontology::one_line;
using ontology::OntologyModel;
using ontology::PendingWrite;
namespace limits = ontology::limits;

namespace fs = std::filesystem;

namespace {

/// The classes of `parents` (each canonical class's direct parents, group_parents) with every class after its
/// parents: Kahn's algorithm, without recursion, so that a deep ontology cannot overflow the stack. The depth
/// and path limits below are counted over this order.
std::vector<std::string> parents_first(const std::map<std::string, std::set<std::string>>& parents) {
  std::map<std::string, std::size_t> waiting;  // parents not yet in the order
  std::map<std::string, std::vector<std::string>> children;
  for (const auto& [c, ps] : parents) {
    waiting.try_emplace(c, 0);
    for (const auto& p : ps) {
      waiting.try_emplace(p, 0);
      children[p].push_back(c);
      ++waiting[c];
    }
  }
  std::vector<std::string> order;
  for (const auto& [c, n] : waiting)
    if (n == 0) order.push_back(c);
  for (std::size_t i = 0; i < order.size(); ++i)
    for (const auto& child : children[order[i]])
      if (--waiting[child] == 0) order.push_back(child);
  return order;
}

/// The parents of `c` in `parents`, or none.
const std::set<std::string>& parents_of(const std::map<std::string, std::set<std::string>>& parents,
                                        const std::string& c) {
  static const std::set<std::string> none;
  const auto it = parents.find(c);
  return it == parents.end() ? none : it->second;
}

/// The longest rdfs:subClassOf chain of the header's classes (roots: 1).
std::size_t subclass_depth(const std::map<std::string, std::set<std::string>>& parents) {
  std::map<std::string, std::size_t> depth;
  std::size_t deepest = 0;
  for (const auto& c : parents_first(parents)) {
    std::size_t d = 1;
    for (const auto& p : parents_of(parents, c)) d = std::max(d, depth[p] + 1);
    deepest = std::max(deepest, depth[c] = d);
  }
  return deepest;
}

/// How many IRIs the header's list of classes with several parents holds (header_writer's joins()), or the first
/// count past `limit`.
std::size_t join_ancestors(const OntologyModel& model, const std::map<std::string, std::set<std::string>>& parents,
                           std::size_t limit) {
  std::size_t total = 0;
  for (const auto& [iri, ps] : parents)
    if (ps.size() > 1 && (total += model.ancestors(iri).size()) > limit) break;
  return total;
}

/// How many rdfs:subClassOf paths lead from the header's classes to their ancestors, summed over the classes,
/// or the first count past `limit`. g++ walks the base classes of a class along each path: a lattice of classes
/// with two parents each has 2^depth paths from its deepest class, and 20 wide and 22 deep took g++ 87 s for 440
/// classes on 2026-12-22 (clang++ 0.5 s). A class has one path through each parent plus each of the parent's.
std::size_t inheritance_paths(const std::map<std::string, std::set<std::string>>& parents, std::size_t limit) {
  std::map<std::string, std::size_t> paths;  // class -> paths from it up, saturated at limit + 1
  std::size_t total = 0;
  for (const auto& c : parents_first(parents)) {
    std::size_t here = 0;
    for (const auto& p : parents_of(parents, c)) here = std::min(limit + 1, here + 1 + paths[p]);
    if ((total += paths[c] = here) > limit) return limit + 1;
  }
  return total;
}

/// What a header can hold and still compile in reasonable time (docs/hardening.md, "Limits").
void check_generation_limits(const OntologyModel& model, const std::string& first_file) {
  const std::size_t entities = model.classes.size() + model.properties.size();
  if (entities > limits::generated_entities)
    throw InputError({first_file, 0}, "the ontology has " + std::to_string(entities) +
                                          " classes and properties, too many for one header; " +
                                          limits::limit_text(limits::generated_entities));
  const auto parents = group_parents(model);  // the header's inheritance, which the other limits are about
  if (const std::size_t d = subclass_depth(parents); d > limits::subclass_depth)
    throw InputError({first_file, 0}, "an rdfs:subClassOf chain " + std::to_string(d) + " classes deep; " +
                                          limits::limit_text(limits::subclass_depth));
  if (const std::size_t n = join_ancestors(model, parents, limits::join_ancestors); n > limits::join_ancestors)
    throw InputError({first_file, 0}, "the classes with several parents are subsumed by more than " +
                                          std::to_string(limits::join_ancestors) + " classes in all; " +
                                          limits::limit_text(limits::join_ancestors));
  if (inheritance_paths(parents, limits::inheritance_paths) > limits::inheritance_paths)
    throw InputError({first_file, 0}, "the classes reach their ancestors along more than " +
                                          std::to_string(limits::inheritance_paths) +
                                          " rdfs:subClassOf paths in all (classes with several parents, stacked); " +
                                          limits::limit_text(limits::inheritance_paths));
}

}  // namespace

bool is_set_name(const std::string& name) {
  if (name.empty() || name.size() > 128) return false;
  for (const unsigned char c : name)
    if (std::isalnum(c) == 0 && c != '_' && c != '-') return false;
  return std::isalpha(static_cast<unsigned char>(name[0])) != 0 || name[0] == '_';
}

std::string check_gen_options(GenOptions& o) {
  if (o.name.empty() && !o.name_given && !o.files.empty()) o.name = fs::path(o.files.front()).stem().string();
  if (!is_set_name(o.name))
    return std::string(o.name_given ? "--name" : "the header's name (from the first file; give --name)") + " '" +
           o.name + "' is not a name: use letters, digits, '_' and '-', starting with a letter or '_'";
  if (!o.outer_namespace.empty() && cpp_identifier(o.outer_namespace) != o.outer_namespace)
    return "--namespace '" + o.outer_namespace + "' is not a C++ identifier";
  return {};
}

int generate(const GenOptions& o, std::ostream& out, std::ostream& err) {
  LoadOptions load;
  load.files = o.files;
  load.search_path = o.search_path;
  const std::string& name = o.name;
  const std::string& out_dir = o.out_dir;
  const std::string& outer = o.outer_namespace;
  const bool quiet = o.quiet;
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
      err << e.what() << "\nezskiros gen: " << one_line(target.string())
          << " was replaced but its digest was not: regenerate before building\n";
      return 3;  // app::exit_code::partly_written
    }
    if (!quiet)
      out << "ezskiros gen: wrote " << one_line(target.string()) << " (" << model.classes.size() << " classes, "
          << model.properties.size() << " properties)\n";
    return 0;
  } catch (const InputError& e) {
    for (const auto& w : diag.warnings()) err << w << "\n";
    err << e.what() << "\n";
    return 2;
  } catch (const fs::filesystem_error& e) {
    err << "ezskiros gen: " << one_line(e.what()) << "\n";
    return 2;
  }
}

}  // namespace ezs::codegen
