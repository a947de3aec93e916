// Scene typing against the ontology loaded at launch: classes exist, relations respect domain and range,
// functional properties have one value, literals parse as their datatype.
#include <map>

#include "ezskiros/runtime/launch_checker.hpp"
#include "ezskiros/runtime/literals.hpp"
#include "ezskiros/runtime/type_constraints.hpp"

namespace ezs::runtime {

using ontology::TypeConstraint;

void check_scene(const WorldModel& w, const std::string& file, Report& report) {
  const ontology::OntologyModel& m = w.ontology();
  for (const auto& entry : w.elements()) {
    const std::string& id = entry.first;
    const Element& e = entry.second;
    const std::string who = w.curie(id);
    bool known = true;
    std::vector<const std::string*> types{&e.type};
    for (const auto& o : e.other_types) types.push_back(&o);
    for (const std::string* t : types) {
      auto c = m.classes.find(*t);
      if (c == m.classes.end() || !c->second.declared) {
        report.error("unknown-class", file, e.line,
                     who + " is of class " + m.curie(*t) + ", which the ontology does not declare");
        known = false;
      }
    }
    // Data values: known data property, domain, datatype, functional.
    std::map<std::string, int> data_count;
    for (const auto& d : e.data) {
      auto p = m.properties.find(d.property);
      if (p == m.properties.end()) {
        report.error("unknown-property", file, d.line,
                     who + " has data property " + m.curie(d.property) + ", which the ontology does not declare");
        continue;
      }
      if (p->second.kind != ontology::PropertyKind::data) {
        report.error("property-kind", file, d.line,
                     who + ": " + m.curie(d.property) + " is an object property but has a literal value");
        continue;
      }
      const TypeConstraint domain = m.effective_domain(d.property);
      if (known && !satisfies(w, e, domain))
        report.error("scene-domain", file, d.line,
                     who + " (" + m.curie(e.type) + ") is outside the domain of " + m.curie(d.property) + " (" +
                         describe(m, domain) + ")");
      for (const auto& axiom : m.effective_range(d.property))
        for (const auto& dt : axiom)
          if (const std::string why = literal_problem(d.value.lexical, dt); !why.empty())
            report.error(
                "literal-datatype", file, d.line,
                who + " " + m.curie(d.property) + " \"" + d.value.lexical + "\" " + why + " (" + m.curie(dt) + ")");
      if (!d.value.datatype.empty())
        if (const std::string why = literal_problem(d.value.lexical, d.value.datatype); !why.empty())
          report.error("literal-datatype", file, d.line,
                       who + " " + m.curie(d.property) + " \"" + d.value.lexical + "\" " + why + " (" +
                           m.curie(d.value.datatype) + ")");
      if (p->second.functional && ++data_count[d.property] == 2)
        report.error("functional-property", file, d.line,
                     who + " has two values of the functional property " + m.curie(d.property));
    }
    // Relations: known object property, domain, range, functional.
    std::map<std::string, int> rel_count;
    for (const Relation* r : w.relations_of(id)) {
      auto p = m.properties.find(r->property);
      if (p == m.properties.end()) {
        report.error("unknown-property", file, r->line,
                     who + " has relation " + m.curie(r->property) + ", which the ontology does not declare");
        continue;
      }
      if (p->second.kind != ontology::PropertyKind::object) {
        report.error("property-kind", file, r->line,
                     who + ": " + m.curie(r->property) + " is a data property but relates to " + m.curie(r->object));
        continue;
      }
      const TypeConstraint domain = m.effective_domain(r->property);
      if (known && !satisfies(w, e, domain))
        report.error("scene-domain", file, r->line,
                     who + " (" + m.curie(e.type) + ") is outside the domain of " + m.curie(r->property) + " (" +
                         describe(m, domain) + ")");
      const Element* o = w.find(r->object);
      if (o == nullptr) {
        report.warning("relation-target", file, r->line,
                       who + " " + m.curie(r->property) + " " + m.curie(r->object) +
                           ": the object is not an element of the scene");
      } else {
        const TypeConstraint range = m.effective_range(r->property);
        const auto oc = m.classes.find(o->type);
        const bool object_known = oc != m.classes.end() && oc->second.declared;  // else reported as unknown-class
        if (object_known && !satisfies(w, *o, range)) {
          report.error("scene-range", file, r->line,
                       w.curie(o->id) + " (" + m.curie(o->type) + ") is outside the range of " + m.curie(r->property) +
                           " (" + describe(m, range) + "), as the object of " + who);
        } else if (object_known && known) {
          // What the subject's class restricts the property's values to (owl:allValuesFrom).
          const TypeConstraint only = m.value_restriction(e.type, r->property);
          if (!satisfies(w, *o, only))
            report.error("scene-restriction", file, r->line,
                         w.curie(o->id) + " (" + m.curie(o->type) + ") cannot be the " + m.curie(r->property) + " of " +
                             who + ": a " + m.curie(e.type) + " has only " + describe(m, only) + " as its " +
                             m.curie(r->property));
        }
      }
      if (p->second.functional && ++rel_count[r->property] == 2)
        report.error("functional-property", file, r->line,
                     who + " has two values of the functional property " + m.curie(r->property));
    }
  }
}

}  // namespace ezs::runtime
