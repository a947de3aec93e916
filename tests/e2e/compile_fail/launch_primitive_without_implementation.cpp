// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// A primitive skill of the user's in the launcher's list, with no implementation listed: found where the list is.
// EXPECT-ALL: primitive_has_an_implementation_in_the_list<
// EXPECT-GCC: no matching function for call to 'launch<Inspect>\(int&, char\*\*&\)'
// EXPECT-CLANG: no matching function for call to 'launch'
// EXPECT-CLANG: primitive_has_an_implementation_in_the_list<Inspect, Inspect>
// EXPECT-CLANGD: Line [0-9]+: no matching function for call to 'launch'

#include <ezskiros/launch.hpp>

struct Inspect : ezs::Skill<Inspect> {
  static constexpr std::string_view name = "inspect";
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {}
};
struct InspectImpl : ezs::runtime::PrimitiveOf<Inspect> {
  ezs::runtime::Status execute(ezs::runtime::PrimitiveContext&) override { return ezs::runtime::Status::success; }
};

int main(int argc, char** argv) {
#ifdef EZS_CLEAN_TWIN
  return ezs::launch<InspectImpl>(argc, argv);
#else
  return ezs::launch<Inspect>(argc, argv);  // <- error
#endif
}
