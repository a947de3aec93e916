#include "ezskiros/ontology/prefixes.hpp"

#include <algorithm>
#include <cctype>
#include <map>

#include "ezskiros/ontology/rdf_graph.hpp"

namespace ezs::ontology {

std::string derive_prefix(const std::string& ns) {
  static const std::map<std::string, std::string> standard = {
      {vocab::rdf, "rdf"}, {vocab::rdfs, "rdfs"}, {vocab::owl, "owl"}, {vocab::xsd, "xsd"}};
  if (auto it = standard.find(ns); it != standard.end()) return it->second;
  std::string s = ns;
  while (!s.empty() && (s.back() == '#' || s.back() == '/')) s.pop_back();
  s = s.substr(s.find_last_of('/') == std::string::npos ? 0 : s.find_last_of('/') + 1);
  for (const char* ext : {".owl", ".ttl", ".rdf", ".xml", ".turtle"}) {
    const std::string e = ext;
    if (s.size() > e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0) s.resize(s.size() - e.size());
  }
  std::string out;
  for (unsigned char c : s) out += std::isalnum(c) != 0 ? static_cast<char>(std::tolower(c)) : '_';
  if (out.empty()) out = "ns";
  return out;
}

void assign_prefixes(OntologyModel& model, Diagnostics& diag) {
  // Namespaces with declared entities win a contested prefix over those only referenced; then IRI order.
  std::map<std::string, int> declared;  // namespace -> number of declared entities
  auto note = [&](const std::string& iri, bool is_declared) {
    auto [ns, local] = split_iri(iri);
    declared[ns] += is_declared ? 1 : 0;
  };
  for (const auto& [iri, c] : model.classes) note(iri, c.declared);
  for (const auto& [iri, p] : model.properties) note(iri, p.declared);
  for (const auto& [iri, i] : model.individuals) note(iri, true);

  std::map<std::string, std::vector<std::string>> by_prefix;
  for (const auto& [ns, n] : declared) by_prefix[derive_prefix(ns)].push_back(ns);

  model.prefixes.clear();
  std::set<std::string> taken;
  for (const auto& [prefix, unused] : by_prefix) taken.insert(prefix);
  for (auto& [prefix, namespaces] : by_prefix) {
    std::sort(namespaces.begin(), namespaces.end(), [&](const std::string& a, const std::string& b) {
      if (declared[a] != declared[b]) return declared[a] > declared[b];
      return a < b;
    });
    model.prefixes[namespaces.front()] = prefix;
    for (std::size_t i = 1; i < namespaces.size(); ++i) {
      std::string alt;
      for (int n = static_cast<int>(i) + 1;; ++n) {
        alt = prefix + std::to_string(n);
        if (taken.insert(alt).second) break;
      }
      model.prefixes[namespaces[i]] = alt;
      diag.warn({}, "namespace <" + namespaces[i] + "> would also get prefix '" + prefix + "' (taken by <" +
                        namespaces.front() + ">); using '" + alt + "'");
    }
  }
}

}  // namespace ezs::ontology
