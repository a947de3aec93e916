// A default must be a literal of the parameter's datatype: Duration is an xsd:float, "long" is text.
// clang-format off
// EXPECT-ALL: a parameter's default must be a literal of its datatype
// EXPECT-ALL: docs/troubleshooting.md#default-value
// EXPECT-GCC: default_wrong_datatype.cpp:19:3: note: in expansion of macro .EZS_REQUIRED.
// EXPECT-CLANG: default_wrong_datatype.cpp:19:3: error: static_assert failed
// EXPECT-CLANG: default_value_for< ::std::remove_cvref_t<decltype\("long"\)>, ezs::xsd::float_>' evaluated to false
// EXPECT-CLANGD: static_assert failed
// clang-format on
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct Wait : ezs::Skill<Wait> {
  static constexpr std::string_view name = "wait";
#ifdef EZS_CLEAN_TWIN
  EZS_REQUIRED(ezs::xsd::float_, Duration, 0.5);
#else
  // the line the diagnostics name:
  EZS_REQUIRED(ezs::xsd::float_, Duration, "long");
#endif
  constexpr void description() {}
};
EZS_SKILL_CHECK(Wait);
