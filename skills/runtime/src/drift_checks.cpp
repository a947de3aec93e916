// Drift: the compiled skills use classes and properties of the ontology they were compiled against; each of
// them must exist in the ontology loaded at launch with the same typing.
#include <cstdio>
#include <map>
#include <set>

#include "ezskiros/runtime/launch_checker.hpp"

namespace ezs::runtime {

namespace {
/// Entity IRI -> the first skill and parameter or condition that uses it.
std::map<std::string, std::string> used_entities(const SkillRegistry& skills) {
  std::map<std::string, std::string> used;
  for (const auto& name : skills.names()) {
    const skill_info& s = *skills.find(name)->info;
    for (std::size_t i = 0; i < s.param_count; ++i)
      if (s.params[i].type == param_type::element)
        used.try_emplace(std::string(s.params[i].cls->iri),
                         "skill '" + name + "' parameter '" + std::string(s.params[i].name) + "'");
    for (int k = 0; k < 3; ++k)
      for (std::size_t i = 0; i < s.set_sizes[k]; ++i) {
        const condition_record& c = s.sets[k][i];
        const std::string at = "skill '" + name + "' (line " + std::to_string(c.at.line) + ")";
        if (c.property != nullptr) used.try_emplace(std::string(c.property->iri), at);
        if (c.type != nullptr) used.try_emplace(std::string(c.type->iri), at);
      }
  }
  return used;
}
std::string hex(std::uint64_t v) {
  char b[24];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(v));
  return b;
}
}  // namespace

void check_drift(const LaunchInputs& in, Report& report) {
  if (in.loaded == nullptr || in.compiled.digest == nullptr || in.skills == nullptr) return;
  const ontology::OntologyModel& loaded = *in.loaded;
  std::map<std::string, const entity_digest*> compiled;
  for (std::size_t i = 0; i < in.compiled.size; ++i)
    compiled[std::string(in.compiled.digest[i].iri)] = &in.compiled.digest[i];
  const std::string file = loaded.ontologies.empty() ? std::string() : loaded.ontologies.front().file;
  bool any = false;
  for (const auto& [iri, user] : used_entities(*in.skills)) {
    auto it = compiled.find(iri);
    if (it == compiled.end()) continue;  // not from this set
    const entity_digest& d = *it->second;
    const bool exists = loaded.classes.count(iri) != 0 || loaded.properties.count(iri) != 0;
    if (!exists) {
      report.error("ontology-drift", file, 0,
                   std::string(d.curie) + ", used by " + user + ", is not in the ontology loaded at launch");
      any = true;
      continue;
    }
    if (loaded.typing(iri, false) != d.typing) {
      report.error("ontology-drift", file, 0,
                   std::string(d.curie) + ", used by " + user + ", differs: compiled '" + std::string(d.shown) +
                       "', loaded '" + loaded.typing(iri, true) + "'");
      any = true;
    }
  }
  if (!any && loaded.fingerprint() != in.compiled.fingerprint)
    report.warning("ontology-drift", file, 0,
                   "the loaded ontology (fingerprint " + hex(loaded.fingerprint()) +
                       ") differs from the compiled one (" + hex(in.compiled.fingerprint) +
                       ") in entities no compiled skill uses");
}

}  // namespace ezs::runtime
