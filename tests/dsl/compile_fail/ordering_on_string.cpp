// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// < needs a numeric datatype; ContainerState is xsd:string.
// EXPECT-ALL: ContainerState
// EXPECT-GCC: no match for 'operator<' \(operand types are 'ezs::data_ref<skiros::ContainerState, 
// EXPECT-GCC: required for the satisfaction of 'ordered_datatype<typename Property::range>' .with Property = skiros::ContainerState.
// EXPECT-CLANG: because 'range_t<skiros::ContainerState>' \(aka 'ezs::xsd::string'\) does not satisfy 'ordered_datatype'
// EXPECT-CLANGD: Line [0-9]+: invalid operands to binary expression
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct Grip : ezs::Skill<Grip> {
  static constexpr std::string_view name = "grip";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);

  constexpr void description() {
#ifdef EZS_CLEAN_TWIN
    pre += Gripper.ContainerState() != "Full";
#else
    pre += Gripper.ContainerState() < "Full";  // <- error
#endif
  }
};
