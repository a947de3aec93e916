#include "ezskiros/ontology/ontology_loader.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include "ezskiros/ontology/ontology_builder.hpp"
#include "ezskiros/ontology/rdf_xml_reader.hpp"
#include "ezskiros/ontology/turtle_reader.hpp"

namespace ezs::ontology {

namespace fs = std::filesystem;

namespace {

struct Import {
  std::string iri;
  SourceLoc where;
};

/// The owl:Ontology IRIs a graph declares, and the owl:imports it makes.
void ontology_header(const RdfGraph& g, std::set<std::string>& provides, std::vector<Import>& imports) {
  const std::string type = std::string(vocab::rdf) + "type";
  const std::string ontology = std::string(vocab::owl) + "Ontology";
  const std::string import = std::string(vocab::owl) + "imports";
  for (const auto& t : g.triples) {
    if (t.predicate.value == type && t.object.value == ontology && t.subject.is_iri()) provides.insert(t.subject.value);
    if (t.predicate.value == import && t.object.is_iri()) imports.push_back({t.object.value, {g.file, t.line}});
  }
}

std::string strip_hash(std::string iri) {
  while (!iri.empty() && (iri.back() == '#' || iri.back() == '/')) iri.pop_back();
  return iri;
}

// The extensions an imported ontology's file may have, in the order tried after the bare name.
const char* const kExtensions[] = {".owl", ".ttl", ".rdf", ".owx", ".ofn", ".nt", ".nq", ".trig", ".xml", ".turtle"};

/// The first `name` or `name` + a known extension in the search path's directories.
std::string find_by_name(const std::vector<std::string>& search_path, const std::string& name) {
  if (name.empty()) return {};
  for (const auto& dir : search_path) {
    std::vector<std::string> candidates{name};
    for (const char* ext : kExtensions) candidates.push_back(name + ext);
    for (const auto& candidate : candidates) {
      std::error_code ec;
      if (fs::is_regular_file(fs::path(dir) / candidate, ec)) return (fs::path(dir) / candidate).string();
    }
  }
  return {};
}

/// The first file (by name, per directory) in the search path that declares ontology `iri`: an import whose
/// file is named otherwise (`skiros.owl` imported as <http://.../skiros/skiros>, a copy in another syntax).
/// Files that do not read are skipped: they are not what this import asked for.
std::string find_by_ontology_iri(const std::vector<std::string>& search_path, const std::string& iri) {
  for (const auto& dir : search_path) {
    std::error_code ec;
    std::vector<fs::path> files;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string ext = it->path().extension().string();
      const bool known =
          std::any_of(std::begin(kExtensions), std::end(kExtensions), [&](const char* e) { return ext == e; });
      if (known && it->is_regular_file(ec)) files.push_back(it->path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      try {
        std::set<std::string> provides;
        std::vector<Import> imports;
        ontology_header(read_rdf_file(f.string()), provides, imports);
        for (const auto& p : provides)
          if (strip_hash(p) == strip_hash(iri)) return f.string();
      } catch (const InputError&) {
      }
    }
  }
  return {};
}

}  // namespace

std::vector<RdfGraph> load_graphs(const LoadOptions& options, Diagnostics& diag) {
  std::vector<RdfGraph> graphs;
  std::set<std::string> seen_files;
  std::set<std::string> provided;  // ontology IRIs loaded so far
  std::vector<Import> pending;

  auto load = [&](const std::string& path) {
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(path, ec);
    const std::string key = ec ? path : canonical.string();
    if (!seen_files.insert(key).second) return;
    if (!fs::is_regular_file(path, ec)) throw InputError({path, 0}, "cannot open file: no such file");
    graphs.push_back(read_rdf_file(path));
    if (graphs.back().named_graph_triples > 0)
      diag.warn({path, 0}, std::to_string(graphs.back().named_graph_triples) +
                               " statements in named graphs ignored: ezskiros reads the default graph");
    std::set<std::string> provides;
    std::vector<Import> imports;
    ontology_header(graphs.back(), provides, imports);
    for (const auto& p : provides) provided.insert(strip_hash(p));
    pending.insert(pending.end(), imports.begin(), imports.end());
  };

  for (const auto& f : options.files) load(f);
  // Imports: resolved against what was loaded, then the search path by the IRI's last segment (bare or
  // with a known extension), then by the ontology IRI the files there declare. The provided set makes
  // import cycles terminate.
  while (!pending.empty()) {
    const Import imp = pending.front();
    pending.erase(pending.begin());
    if (provided.count(strip_hash(imp.iri))) continue;
    std::string name = strip_hash(imp.iri);
    name = name.substr(name.find_last_of('/') + 1);
    std::string found = find_by_name(options.search_path, name);
    if (found.empty()) found = find_by_ontology_iri(options.search_path, imp.iri);
    if (found.empty()) {
      std::string dirs;
      for (const auto& d : options.search_path) dirs += (dirs.empty() ? "" : ", ") + d;
      throw InputError(imp.where, "owl:imports <" + imp.iri + "> not found: no file given or on the search path " +
                                      "declares that ontology and no '" + name +
                                      "' (bare or with a known extension) is on the search path" +
                                      (dirs.empty() ? " (empty)" : " (" + dirs + ")") +
                                      "; pass the file or add its directory with --search-path");
    }
    const std::size_t before = graphs.size();
    load(found);
    if (graphs.size() > before && !provided.count(strip_hash(imp.iri))) {
      diag.warn(imp.where, "owl:imports <" + imp.iri + "> was resolved to " + found +
                               ", which does not declare that ontology IRI");
      provided.insert(strip_hash(imp.iri));
    }
  }
  return graphs;
}

OntologyModel load_ontology(const LoadOptions& options, Diagnostics& diag) {
  return build_model(load_graphs(options, diag), diag);
}

}  // namespace ezs::ontology
