// A port of skiros2_examples' avoid-the-turtles demo, built on the turtlesim port. Upstream:
// RobotLabLTH/skiros2_examples, src/skiros2_examples/turtlesim_example/avoid_the_turtles_demo.py. Upstream's
// expand() looks turtles up in the world model by label and names them in a list fixed in the file; what that
// becomes in the DSL, and what upstream leaves unprovided, is said at each skill.
#pragma once

#include "examples_turtlesim_skills.hpp"

namespace port::avoid_the_turtles {

namespace ts = port::turtlesim_example;

/// avoid_the_turtles_setup: spawns the three enemies in a row, SuperT and MissyT. Upstream loops over the
/// names fixed in the file, so the tree is known at compile time: here the loop unrolled. Upstream also
/// remaps each spawn's `Turtle` to the turtle's name; Spawn has no parameter `Turtle`, which the DSL rejects
/// where the remap is written (names_a_parameter_of), so the port has none.
struct Setup : ezs::Skill<Setup> {
  static constexpr std::string_view name = "avoid_the_turtles_setup";
  constexpr void description() {}
  constexpr auto expand() const {
    using namespace ezs;
    using S = ts::Spawn;
    return sequence(
        child<S>(specify<"Name">("Nina"), specify<"Y">(2.0), specify<"X">(4.5), specify<"Rotation">(90.0)),
        child<S>(specify<"Name">("Pinta"), specify<"Y">(2.0), specify<"X">(5.5), specify<"Rotation">(90.0)),
        child<S>(specify<"Name">("SantaMaria"), specify<"Y">(2.0), specify<"X">(6.5), specify<"Rotation">(90.0)),
        child<S>(specify<"Name">("SuperT"), specify<"Y">(5.0), specify<"X">(9.5), specify<"Rotation">(0.0)),
        child<S>(specify<"Name">("MissyT"), specify<"Y">(5.0), specify<"X">(1.5), specify<"Rotation">(0.0)));
  }
};

/// PatrolBaF (back_and_forth): forward and back by 5.0 in Duration each way, for 10000 s. Its Turtle is a
/// cora:Robot, as upstream: Move's (a turtlebot:Turtle) is narrower, and a robot given may be a turtle, so the
/// tree is accepted; the launch check holds the element given against each.
struct BackAndForth : ezs::Skill<BackAndForth> {
  static constexpr std::string_view name = "back_and_forth";
  EZS_REQUIRED(cora::Robot, Turtle);
  EZS_REQUIRED(ezs::xsd::float_, Duration);
  constexpr void description() {}
  ezs::any_tree expand(const ezs::StartValues& v) const {
    using namespace ezs;
    const double d = v.number(Duration);
    return parallel_ff(
        sequence_star(child<ts::Move>(specify<"Distance">(5.0), specify<"Angle">(0.0), specify<"Duration">(d)),
                      child<ts::Move>(specify<"Distance">(-5.0), specify<"Angle">(0.0), specify<"Duration">(d))),
        child<std_lib::Wait>(specify<"Duration">(10000.0)));
  }
};

/// avoid_the_turtles_run: the three enemies patrol, each slower than the one before (3, 5 and 7 s a way).
/// Upstream finds each in the world model by its label (`resolve_element(Element("cora:Robot",
/// "turtlebot:Nina"))`) inside expand() and passes it through a blackboard key named after it. The DSL grounds
/// an element from a relation to one it is given, and a turtle's name relates it to nothing: the port takes the
/// three as parameters, which the task names (`Nina="turtlebot:Nina"`), and the launch check holds each against
/// the scene.
struct Run : ezs::Skill<Run> {
  static constexpr std::string_view name = "avoid_the_turtles_run";
  EZS_REQUIRED(turtlebot::Turtle, Nina);
  EZS_REQUIRED(turtlebot::Turtle, Pinta);
  EZS_REQUIRED(turtlebot::Turtle, SantaMaria);
  constexpr void description() {}
  constexpr auto expand() const {
    using namespace ezs;
    return parallel_ff(child<BackAndForth>(remap<"Turtle">(Nina), specify<"Duration">(3.0)),
                       child<BackAndForth>(remap<"Turtle">(Pinta), specify<"Duration">(5.0)),
                       child<BackAndForth>(remap<"Turtle">(SantaMaria), specify<"Duration">(7.0)));
  }
};

/// PoseController, the description upstream's supert_controller registers (`setDescription(PoseController(),
/// ...)`, turtlesim_primitives.py): Catch (default True), Turtle, Target, Linear and Angular (outputs), MinVel.
/// Upstream's SupertController description (Turtle, Target), which nothing registers, is not ported.
struct PoseController : ezs::Skill<PoseController> {
  static constexpr std::string_view name = "supert_controller";
  EZS_REQUIRED(ezs::xsd::boolean, Catch, true);
  EZS_REQUIRED(turtlebot::Turtle, Turtle);
  EZS_REQUIRED(sumo::Object, Target);
  EZS_OPTIONAL(ezs::xsd::float_, Linear);
  EZS_OPTIONAL(ezs::xsd::float_, Angular);
  EZS_OPTIONAL(ezs::xsd::float_, MinVel);
  constexpr void description() {}
};

/// super_t_coordinator: SuperT chases its target while the others move. Upstream declares Turtle and Duration
/// (PatrolBaF's) and uses neither: it looks SuperT up by label, and gives the controller no Target, Monitor no
/// Name and Command no velocities. The DSL rejects each of those (unprovided-parameter). The port's Turtle is
/// SuperT and its Target (added) the turtle to catch; Monitor gets SuperT's name; and, as in follow, Command
/// follows the controller in a sequence, so that it starts with the velocities the controller computed.
struct SuperTCoordinator : ezs::Skill<SuperTCoordinator> {
  static constexpr std::string_view name = "super_t_coordinator";
  EZS_REQUIRED(turtlebot::Turtle, Turtle);
  EZS_REQUIRED(turtlebot::Turtle, Target);  // not upstream: see above
  EZS_REQUIRED(ezs::xsd::float_, Duration);
  constexpr void description() {}
  constexpr auto expand() const {
    using namespace ezs;
    return parallel_fs(child<ts::Monitor>(specify<"Name">("SuperT")),
                       sequence(child<PoseController>(specify<"MinVel">(2.0)), child<ts::Command>()),
                       child<std_lib::Wait>(specify<"Duration">(10000.0)));
  }
};

}  // namespace port::avoid_the_turtles
