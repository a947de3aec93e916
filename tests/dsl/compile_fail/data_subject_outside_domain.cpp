// ContainerState's domain is EndEffector or Container; a Robot has none.
// EXPECT-ALL: ContainerState
// EXPECT-GCC: no matching function for call to .*::ContainerState\(\)
// EXPECT-GCC: C = cora::Robot. Required = ezs::union_of<rparts::EndEffector, skiros::Container>
// EXPECT-CLANG: no matching member function for call to 'ContainerState'
// EXPECT-CLANG: class_is_subsumed_by<Robot, union_of<EndEffector, Container> >::value' evaluated to false
// EXPECT-CLANGD: Line [0-9]+: no matching member function for call to 'ContainerState'
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

struct Grip : ezs::Skill<Grip> {
  static constexpr std::string_view name = "grip";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(cora::Robot, Robot);

  constexpr void description() {
#ifdef EZS_CLEAN_TWIN
    pre += Gripper.ContainerState() == "Empty";
#else
    pre += Robot.ContainerState() == "Empty";  // <- error
#endif
  }
};
