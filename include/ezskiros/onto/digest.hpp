// What the launcher knows of the ontology the skills were compiled against, entity by entity: generated into
// <ezskiros/onto/NAME_digest.hpp> next to the types, so that drift at launch is listed per entity.
#pragma once

#include <cstddef>
#include <string_view>

namespace ezs {

struct entity_digest {
  std::string_view iri;
  std::string_view curie;
  std::string_view typing;  // canonical, by IRI: what a drift check compares
  std::string_view shown;   // the same with CURIEs: what a drift message shows
};

}  // namespace ezs
