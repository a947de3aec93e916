// The EXPECT lines are regexes on one line each, and the mistakes stay as written: not formatted.
// clang-format off
// super_t_coordinator as upstream writes it (skiros2_examples, avoid_the_turtles_demo.py): the controller it
// starts has a required Target, and nothing gives it one. The port (examples_avoid_the_turtles.hpp) adds the
// parameter; without it, the DSL names the parent, the child, the parameter and the child<> line.
// EXPECT-ALL: required_child_parameter_is_not_provided__see_troubleshooting_md_unprovided_parameter
// EXPECT-GCC: ezs::diagnostic::unprovided\(.*\[with .*Parent = ezs::fixed_string<20>{"super_t_coordinator"}; .*Child = ezs::fixed_string<18>{"supert_controller"}; .*Parameter = ezs::fixed_string<7>{"Target"}; unsigned int Line = 26; .*DidYouMean = ezs::fixed_string<1>{""}\]
// EXPECT-CLANG: in call to 'unprovided\(&"super_t_coordinator"\[0\], &"supert_controller"\[0\], &"Target"\[0\], 26, &""\[0\]\)'
// EXPECT-CLANGD: static_assert expression is not an integral constant expression
#include "examples_avoid_the_turtles.hpp"

namespace at = port::avoid_the_turtles;
namespace ts = port::turtlesim_example;

struct SuperTCoordinator : ezs::Skill<SuperTCoordinator> {
  static constexpr std::string_view name = "super_t_coordinator";
  EZS_REQUIRED(turtlebot::Turtle, Turtle);
  EZS_REQUIRED(ezs::xsd::float_, Duration);
#ifdef EZS_CLEAN_TWIN
  EZS_REQUIRED(turtlebot::Turtle, Target);
#endif
  constexpr void description() {}
  constexpr auto expand() const {
    using namespace ezs;
    return parallel_fs(child<ts::Monitor>(specify<"Name">("SuperT")),
                       sequence(child<at::PoseController>(specify<"MinVel">(2.0)), child<ts::Command>()),
                       child<port::std_lib::Wait>(specify<"Duration">(10000.0)));
  }
};
EZS_SKILL_CHECK(SuperTCoordinator);
