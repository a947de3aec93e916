// The DSL is header-only: a program that includes only <ezskiros/ezskiros.hpp> and a generated header,
// checks a skill at compile time and traces it at run time, links with no library at all.
#include <ezskiros/dsl/trace.hpp>
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct Place : ezs::Skill<Place> {
  static constexpr std::string_view name = "place";
  EZS_REQUIRED(skiros::Product, Object);
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Location, PlacingLocation);
  constexpr void description() {
    pre += Gripper.contain(Object);
    post += PlacingLocation.contain(Object);
    post += ~Gripper.contain(Object);
  }
};
EZS_SKILL_CHECK(Place);

int main() {
  const ezs::skill_info& t = ezs::trace_of<Place>();
  const auto post = t.set(ezs::condition_set_id::post);
  return t.parameters().size() == 3 && post.size() == 2 && post[0].property->curie == "skiros:contain" ? 0 : 1;
}
