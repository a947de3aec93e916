// Overlapping ontologies in one program, done as docs/ontology-codegen.md#overlapping-ontologies says: one
// header for the whole closure. A robot description that imports skiros.owl (pyrobosim's robi.owl, with its
// rooms, doors and food), the real SkiROS2 set and the project's overlay, generated under the name the
// skill library includes: the library's skills and the robot's own classes in one translation unit.
#include <ezskiros/library/registry.hpp>

static_assert(std::derived_from<skiros::Fridge, skiros::OpenableLocation>);  // from robi.owl
static_assert(std::derived_from<skiros::Workstation, skiros::Location>);     // from the overlay
static_assert(ezs::curie_v<skiros::Fridge> == "skiros:Fridge");

template <class... P, class... C>
consteval bool all_checked(ezs::library::skill_list<P...>, ezs::library::skill_list<C...>) {
  return ezs::check_descriptions<P..., C...>();
}
static_assert(all_checked(ezs::library::primitive_skills{}, ezs::library::compound_skills{}));

// A skill of the robot's own: bring something to the fridge.
struct StoreInFridge : ezs::Skill<StoreInFridge> {
  static constexpr std::string_view name = "store_in_fridge";
  EZS_REQUIRED(skiros::Product, Object);
  EZS_REQUIRED(skiros::Fridge, Fridge);
  constexpr void description() { post += Fridge.contain(Object); }
};
EZS_SKILL_CHECK(StoreInFridge);

int main() {}
