// ContainerState's range is xsd:string: the value must be a string, not the number 3.
// clang-format off
// EXPECT-ALL: ContainerState
// EXPECT-GCC: no match for 'operator==' \(operand types are 'ezs::data_ref<skiros::ContainerState, rparts::GripperEffector>' and 'int'\)
// EXPECT-GCC: no known conversion for argument 1 from 'int' to .*'ezs::typed_value<ezs::xsd::string>'
// EXPECT-CLANG: invalid operands to binary expression \('data_ref<skiros::ContainerState, rparts::GripperEffector>' and 'int'\)
// EXPECT-CLANG: no known conversion from 'int' to .*'typed_value<ezs::xsd::string>'
// EXPECT-CLANGD: Line [0-9]+: invalid operands to binary expression \('data_ref<skiros::ContainerState, rparts::GripperEffector>' and 'int'\)
// clang-format on
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct Grip : ezs::Skill<Grip> {
  static constexpr std::string_view name = "grip";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);

  constexpr void description() {
#ifdef EZS_CLEAN_TWIN
    pre += Gripper.ContainerState() == "Empty";
#else
    pre += Gripper.ContainerState() == 3;  // <- error
#endif
  }
};
