#include "ezskiros/runtime/term_relation_checks.hpp"

#include "ezskiros/runtime/literals.hpp"
#include "ezskiros/runtime/type_constraints.hpp"

namespace ezs::runtime {

void check_term_relations(const skill_info& s, const Binding& values, const ontology::OntologyModel& m,
                          const WorldModel& world, const ValueSite& site, Report& report) {
  const auto value = [&](int param) -> const std::string& { return values[static_cast<std::size_t>(param)]; };
  const auto given = [&](int param) {
    return static_cast<std::size_t>(param) < site.given.size() ? site.given[static_cast<std::size_t>(param)]
                                                               : std::string();
  };
  const auto error = [&](const std::string& message) {
    report.error("term-relation", site.file, site.line, site.head + message);
  };
  for (std::size_t i = 0; i < s.term_relation_count; ++i) {
    const term_relation_record& r = s.term_relations[i];
    const std::string& property = value(r.property);
    const auto p = m.properties.find(property);
    if (property.empty() || p == m.properties.end()) continue;  // an unknown term is reported on its own
    const std::string rel = std::string(s.params[r.property].name) + " " + m.curie(property) + given(r.property);
    const auto name = [&](int param) { return std::string(s.params[param].name); };
    const std::string& subject = value(r.subject);
    const std::string& object = value(r.object);
    const Element* e = subject.empty() ? nullptr : world.find(subject);
    const ontology::TypeConstraint domain = m.effective_domain(property);
    if (e != nullptr && !satisfies(world, *e, domain))
      error(name(r.subject) + " " + m.curie(subject) + given(r.subject) + " (a " + m.curie(e->type) +
            ") is outside the domain of " + rel + " (" + describe(m, domain) + ")");
    if (object.empty()) continue;
    const ontology::TypeConstraint range = m.effective_range(property);
    const std::string object_text = name(r.object) + " " + m.curie(object) + given(r.object);
    if (p->second.kind == ontology::PropertyKind::object) {
      const Element* o = world.find(object);
      const ontology::TypeConstraint only =
          e != nullptr ? m.value_restriction(e->type, property) : ontology::TypeConstraint{};
      if (o != nullptr && !satisfies(world, *o, range))
        error(object_text + " (a " + m.curie(o->type) + ") is outside the range of " + rel + " (" + describe(m, range) +
              ")");
      else if (o != nullptr && !satisfies(world, *o, only))
        error(object_text + " (a " + m.curie(o->type) + ") cannot be the " + rel + " of " + m.curie(subject) + ": a " +
              m.curie(e->type) + " has only " + describe(m, only) + " as its " + m.curie(property));
      else if (o == nullptr && s.params[r.object].type == param_type::literal)
        error(rel + " is an object property; " + name(r.object) + " is the literal \"" + object + "\"" +
              given(r.object));
    } else if (range.size() == 1 && range.front().size() == 1) {
      if (const std::string why = literal_problem(object, *range.front().begin()); !why.empty())
        error(name(r.object) + " is \"" + object + "\"" + given(r.object) + ", which " + why + " (the range of " + rel +
              ", " + m.curie(*range.front().begin()) + ")");
    }
  }
}

}  // namespace ezs::runtime
