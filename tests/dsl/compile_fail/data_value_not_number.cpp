// Weight's range is xsd:float: the value must be a number, not a string.
// clang-format off
// EXPECT-ALL: Weight
// EXPECT-GCC: no match for 'operator<' \(operand types are 'ezs::data_ref<skiros::Weight, skiros::Product>' and 'const char .6.'\)
// EXPECT-GCC: no known conversion for argument 1 from 'const char .6.' to .*'ezs::typed_value<ezs::xsd::float_>'
// EXPECT-CLANG: invalid operands to binary expression \('data_ref<skiros::Weight, skiros::Product>' and 'const char.6.'\)
// EXPECT-CLANG: no known conversion from 'const char.6.' to .*'typed_value<ezs::xsd::float_>'
// EXPECT-CLANGD: Line [0-9]+: invalid operands to binary expression
// clang-format on
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct Lift : ezs::Skill<Lift> {
  static constexpr std::string_view name = "lift";
  EZS_REQUIRED(skiros::Product, Object);

  constexpr void description() {
#ifdef EZS_CLEAN_TWIN
    pre += Object.Weight() < 2.5;
#else
    pre += Object.Weight() < "heavy";  // <- error
#endif
  }
};
