// A user's launcher (docs/architecture.md#public-surface): the library plus one skill of theirs, checked at compile
// time.
#include <ezskiros/launch.hpp>

struct Inspect : ezs::Skill<Inspect> {
  static constexpr std::string_view name = "inspect";
  EZS_REQUIRED(skiros::Product, Object);
  EZS_INFERRED(skiros::Location, Where);
  constexpr void description() { pre += Where.contain(Object); }
};

int main(int argc, char** argv) {
  return ezs::launch<ezs::library::Pick, ezs::library::Place, Inspect>(argc, argv);
}
