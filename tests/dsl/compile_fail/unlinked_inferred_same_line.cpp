// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// A skill extending another declares a parameter on the same line as one of the base's
// (docs/skiros2-idioms.md#extending-a-description): the check cannot find the blamed parameter's declared type by
// its line, so the diagnostic names the rule and the parameter's name (not its type).
// EXPECT-ALL: inferred_parameter_is_not_linked_to_a_required_or_optional_one__see_troubleshooting_md_unlinked_inferred
// EXPECT-GCC: in 'constexpr' expansion of 'ezs::check_description<PlaceAnywhere>\(\)'
// EXPECT-GCC: untagged_param<Name>::report_unlinked_inferred_parameter\(\) \[with fixed_string<...auto...> Name = ezs::fixed_string<6>\{"Where"\}\]
// EXPECT-CLANG: in call to 'report\(untagged_param<.*>\{\}, nullptr, &"Where"\[0\]\)'
// EXPECT-CLANG: EZS_SKILL_CHECK\(PlaceAnywhere\)
// EXPECT-CLANGD: static_assert expression is not an integral constant expression
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct Place : ezs::Skill<Place> { static constexpr std::string_view name = "place"; EZS_REQUIRED(skiros::Product, Object); constexpr void description() {} }; struct PlaceAnywhere : Place { static constexpr std::string_view name = "place_anywhere"; EZS_INFERRED(skiros::Location, Where);
  constexpr void description() {
    Place::description();
#ifdef EZS_CLEAN_TWIN
    pre += Where.contain(Object);
#else
    post += Where.contain(Object);  // a post-condition grounds nothing
#endif
  }
};
EZS_SKILL_CHECK(PlaceAnywhere);
