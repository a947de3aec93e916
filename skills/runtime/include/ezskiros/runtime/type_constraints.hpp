// Whether an element of the scene satisfies a property's domain or range as the loaded ontology gives it (an
// intersection of unions of classes), and the constraint as text for messages. The scene checks and the task
// checks use the same two functions.
#pragma once

#include <string>

#include "ezskiros/runtime/world_model.hpp"

namespace ezs::runtime {

/// Some class of the element satisfies every axiom of the constraint.
inline bool satisfies(const WorldModel& w, const Element& e, const ontology::TypeConstraint& tc) {
  for (const auto& axiom : tc) {
    bool any = false;
    for (const auto& c : axiom) any |= w.is_a(e, c);
    if (!any) return false;
  }
  return true;
}

/// "skiros:Location or rparts:EndEffector and ..."
inline std::string describe(const ontology::OntologyModel& m, const ontology::TypeConstraint& tc) {
  std::string out;
  for (const auto& axiom : tc) {
    if (!out.empty()) out += " and ";
    std::string u;
    for (const auto& c : axiom) u += (u.empty() ? "" : " or ") + m.curie(c);
    out += u;
  }
  return out;
}

}  // namespace ezs::runtime
