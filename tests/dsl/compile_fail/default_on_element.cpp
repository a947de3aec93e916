// An element parameter has no default (SkiROS2's Element("skiros:Product") is its class, not a value): the
// caller, a remap or the skill manager's grounding gives it.
// clang-format off
// EXPECT-ALL: an element parameter has none
// EXPECT-ALL: docs/troubleshooting.md#default-value
// EXPECT-GCC: default_on_element.cpp:20:3: note: in expansion of macro .EZS_REQUIRED.
// EXPECT-CLANG: default_on_element.cpp:20:3: error: static_assert failed
// EXPECT-CLANG: default_value_for< ::std::remove_cvref_t<decltype\(skiros::contain{}\)>, skiros::Product>' evaluated to false
// EXPECT-CLANGD: static_assert failed
// clang-format on
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct Fetch : ezs::Skill<Fetch> {
  static constexpr std::string_view name = "fetch";
#ifdef EZS_CLEAN_TWIN
  EZS_REQUIRED(skiros::Product, Object);
#else
  // the line the diagnostics name:
  EZS_REQUIRED(skiros::Product, Object, skiros::contain{});
#endif
  constexpr void description() {}
};
EZS_SKILL_CHECK(Fetch);
