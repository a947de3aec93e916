// A user's launcher (docs/architecture.md#public-surface): the library plus one primitive skill of theirs, its
// description and its implementation side by side, checked at compile time and run by the same executor.
#include <ezskiros/launch.hpp>

struct Inspect : ezs::Skill<Inspect> {
  static constexpr std::string_view name = "inspect";
  EZS_REQUIRED(skiros::Product, Object);
  EZS_INFERRED(skiros::Location, Where);
  constexpr void description() { pre += Where.contain(Object); }
};

// Its parameters are the description's members: `c[skill.Where]` is the location grounded for it.
struct InspectImpl : ezs::runtime::PrimitiveOf<Inspect> {
  ezs::runtime::Status execute(ezs::runtime::PrimitiveContext& c) override {
    c.observer.on_message(c.environment.time(), c.path,
                          "inspected " + c.world.curie(c[skill.Object]) + " on " + c.world.curie(c[skill.Where]));
    return ezs::runtime::Status::success;
  }
};

int main(int argc, char** argv) {
  return ezs::launch<ezs::library::Pick, ezs::library::Place, InspectImpl>(argc, argv);
}
