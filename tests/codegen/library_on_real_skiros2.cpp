// The skill library's descriptions, compiled against a header generated from the unmodified SkiROS2 files
// plus ontologies/ezskiros.ttl as an overlay (tests/codegen/CMakeLists.txt): every class and property the
// library uses exists there with the typing it was written for, and every description check passes.
#include <ezskiros/library/registry.hpp>

// The overlay's typing holds on the real set: SkiROS2's own hierarchy plus the overlay's domains and ranges.
static_assert(std::derived_from<skiros::Workstation, skiros::Location>);  // the overlay adds it
static_assert(std::derived_from<skiros::Product, sumo::Object>);          // skirosExtra.owl's second parent
static_assert(std::is_same_v<ezs::range_t<skiros::at>, skiros::Location>);
static_assert(
    std::is_same_v<ezs::super_t<skiros::at>, ezs::type_list<skiros::conditionProperty, skiros::spatiallyRelated>> ||
    std::is_same_v<ezs::super_t<skiros::at>, ezs::type_list<skiros::spatiallyRelated, skiros::conditionProperty>>);

// Every skill of the library, as the `ezskiros` command registers them.
template <class... P, class... C>
consteval bool all_checked(ezs::library::skill_list<P...>, ezs::library::skill_list<C...>) {
  return ezs::check_descriptions<P..., C...>();
}
static_assert(all_checked(ezs::library::primitive_skills{}, ezs::library::compound_skills{}));

int main() {}
