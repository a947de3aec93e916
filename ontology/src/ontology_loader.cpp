#include "ezskiros/ontology/ontology_loader.hpp"

#include <filesystem>
#include <fstream>
#include <set>

#include "ezskiros/ontology/ontology_builder.hpp"
#include "ezskiros/ontology/rdf_xml_reader.hpp"
#include "ezskiros/ontology/turtle_reader.hpp"

namespace ezs::ontology {

namespace fs = std::filesystem;

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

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

}  // namespace

RdfGraph read_rdf_file(const std::string& path) {
  if (ends_with(path, ".ttl") || ends_with(path, ".turtle")) return read_turtle(path);
  if (ends_with(path, ".owl") || ends_with(path, ".rdf") || ends_with(path, ".xml")) return read_rdf_xml(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0}, "cannot open file");
  char c = ' ';
  while (in.get(c) && std::isspace(static_cast<unsigned char>(c)) != 0) {
  }
  return c == '<' ? read_rdf_xml(path) : read_turtle(path);
}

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
    std::set<std::string> provides;
    std::vector<Import> imports;
    ontology_header(graphs.back(), provides, imports);
    for (const auto& p : provides) provided.insert(strip_hash(p));
    pending.insert(pending.end(), imports.begin(), imports.end());
  };

  for (const auto& f : options.files) load(f);
  // Imports: resolved against what was loaded, then the search path by the IRI's last segment. The
  // provided set makes import cycles terminate.
  while (!pending.empty()) {
    const Import imp = pending.front();
    pending.erase(pending.begin());
    if (provided.count(strip_hash(imp.iri))) continue;
    std::string name = strip_hash(imp.iri);
    name = name.substr(name.find_last_of('/') + 1);
    std::string found;
    for (const auto& dir : options.search_path) {
      for (const std::string& candidate : {name, name + ".owl", name + ".ttl"}) {
        std::error_code ec;
        if (!candidate.empty() && fs::is_regular_file(fs::path(dir) / candidate, ec)) {
          found = (fs::path(dir) / candidate).string();
          break;
        }
      }
      if (!found.empty()) break;
    }
    if (found.empty()) {
      std::string dirs;
      for (const auto& d : options.search_path) dirs += (dirs.empty() ? "" : ", ") + d;
      throw InputError(imp.where, "owl:imports <" + imp.iri + "> not found: no file given declares that " +
                                      "ontology and no '" + name + "' is on the search path" +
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
