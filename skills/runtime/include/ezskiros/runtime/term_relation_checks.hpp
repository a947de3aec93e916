// A description's `Relation.relates(Src, Dst)` (term_relation_record) held against the values a launch gives
// the three parameters: the property's domain for Src, its range and the subject's restrictions for Dst, or
// for a data property the literal's datatype (docs/troubleshooting.md#term-relation). Task files and configured
// trees both give such values.
#pragma once

#include <string>
#include <vector>

#include <ezskiros/ezskiros.hpp>

#include "ezskiros/runtime/grounding.hpp"
#include "ezskiros/runtime/report.hpp"
#include "ezskiros/runtime/world_model.hpp"

namespace ezs::runtime {

/// Where a launch gave a skill its parameters' values, for the messages.
struct ValueSite {
  std::string head;  // "skill 'wm_set_relation': "
  /// Per parameter: how its value was given, appended after the value (" (configuration 'k', given at f:3)"),
  /// or empty.
  std::vector<std::string> given;
  std::string file;
  int line = 0;
};

/// Checks each term relation of `skill` as far as `values` (IRIs and literals, by parameter; empty: not known
/// at launch) allows: the domain needs the property and the subject, the range the property and the object.
void check_term_relations(const skill_info& skill, const Binding& values, const ontology::OntologyModel& m,
                          const WorldModel& world, const ValueSite& site, Report& report);

}  // namespace ezs::runtime
