// A port of skiros2_examples' turtlesim example: its compound skills and the descriptions of the primitives
// they use. Upstream: RobotLabLTH/skiros2_examples, src/skiros2_examples/turtlesim_example/turtlesim_skills.py
// (the compound skills), turtlesim_primitives.py (keep_alive, connect, sync_wm, update_detector, the
// controllers) and turtlesim_drivers.py (detect, monitor, command, spawn); the classes from
// owl/turtlesim_robot_description.owl. Half of its compound skills build their tree from their parameters'
// values (`_expand_on_start`, or an expand() that reads `self.params`): here `expand(const ezs::StartValues&)`.
// What differs from upstream, and why, is said at each skill.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <ezskiros/dsl/start_values.hpp>
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

#include "std_lib_utility_primitives.hpp"

namespace port::turtlesim_example {

// ---- primitives (descriptions only) ----------------------------------------------------------------------

/// KeepAlive: no parameters; runs until preempted (what upstream's Repeat and RepeatForever put beside a child).
struct KeepAlive : ezs::Skill<KeepAlive> {
  static constexpr std::string_view name = "keep_alive";
  constexpr void description() {}
};

/// Connect: Name (str, optional): adds the turtle of that name to the world model.
struct Connect : ezs::Skill<Connect> {
  static constexpr std::string_view name = "connect";
  EZS_OPTIONAL(ezs::xsd::string, Name);
  constexpr void description() {}
};

/// Detect: Names (str, optional), an output: the names of the turtles turtlesim publishes, one value each
/// (upstream sets `params["Names"].values`; here the values separated by spaces, StartValues::each).
struct Detect : ezs::Skill<Detect> {
  static constexpr std::string_view name = "detect";
  EZS_OPTIONAL(ezs::xsd::string, Names);
  constexpr void description() {}
};

/// SyncWM: Names (required), Updated (bool, optional, an output).
struct SyncWM : ezs::Skill<SyncWM> {
  static constexpr std::string_view name = "sync_wm";
  EZS_REQUIRED(ezs::xsd::string, Names);
  EZS_OPTIONAL(ezs::xsd::boolean, Updated);
  constexpr void description() {}
};

/// UpdateDetector: Updated (bool, required).
struct UpdateDetector : ezs::Skill<UpdateDetector> {
  static constexpr std::string_view name = "update_detector";
  EZS_REQUIRED(ezs::xsd::boolean, Updated);
  constexpr void description() {}
};

/// Monitor: Name (required). Upstream's State output is a dict, which the DSL does not have; nothing reads it.
struct Monitor : ezs::Skill<Monitor> {
  static constexpr std::string_view name = "monitor";
  EZS_REQUIRED(ezs::xsd::string, Name);
  constexpr void description() {}
};

/// Command: the velocities sent to a turtle. The drivers' Command takes `Name` (a string), but every tree that
/// uses it (move, follow) gives it none: they pass their `Turtle`. Ported with the trees' reading, a Turtle; as
/// upstream declares it, the DSL rejects move and follow (unprovided-parameter 'Name').
struct Command : ezs::Skill<Command> {
  static constexpr std::string_view name = "command";
  EZS_REQUIRED(turtlebot::Turtle, Turtle);
  EZS_REQUIRED(ezs::xsd::float_, Linear);   // linear velocity
  EZS_REQUIRED(ezs::xsd::float_, Angular);  // angular velocity in degrees
  constexpr void description() {}
};

/// Spawn: Name, X, Y, Rotation (required; the numbers default to 0.0).
struct Spawn : ezs::Skill<Spawn> {
  static constexpr std::string_view name = "spawn";
  EZS_REQUIRED(ezs::xsd::string, Name);
  EZS_REQUIRED(ezs::xsd::float_, X, 0.0);
  EZS_REQUIRED(ezs::xsd::float_, Y, 0.0);
  EZS_REQUIRED(ezs::xsd::float_, Rotation, 0.0);
  constexpr void description() {}
};

/// LinearController: Turtle, Target (a sumo:Object), Linear (an output), Gain.
struct LinearController : ezs::Skill<LinearController> {
  static constexpr std::string_view name = "linear_controller";
  EZS_REQUIRED(turtlebot::Turtle, Turtle);
  EZS_REQUIRED(sumo::Object, Target);
  EZS_OPTIONAL(ezs::xsd::float_, Linear);
  EZS_OPTIONAL(ezs::xsd::float_, Gain);
  constexpr void description() {}
};

/// AngularController: as LinearController, with Angular.
struct AngularController : ezs::Skill<AngularController> {
  static constexpr std::string_view name = "angular_controller";
  EZS_REQUIRED(turtlebot::Turtle, Turtle);
  EZS_REQUIRED(sumo::Object, Target);
  EZS_OPTIONAL(ezs::xsd::float_, Angular);
  EZS_OPTIONAL(ezs::xsd::float_, Gain);
  constexpr void description() {}
};

// ---- compound skills -------------------------------------------------------------------------------------

/// connect_all (`_expand_on_start`): one Connect per name, in parallel.
struct ConnectAll : ezs::Skill<ConnectAll> {
  static constexpr std::string_view name = "connect_all";
  EZS_REQUIRED(ezs::xsd::string, Names);
  constexpr void description() {}
  ezs::any_tree expand(const ezs::StartValues& v) const {
    std::vector<ezs::any_tree> connect;
    for (const std::string& turtle : v.each(Names))
      connect.emplace_back(ezs::child<Connect>(ezs::specify<"Name">(turtle)));
    return ezs::parallel_ff(std::move(connect));
  }
};

/// auto_connect: detect the turtles, then connect them (Detect's Names output is ConnectAll's Names).
struct AutoConnect : ezs::Skill<AutoConnect> {
  static constexpr std::string_view name = "auto_connect";
  constexpr void description() {}
  constexpr auto expand() const { return ezs::sequence(ezs::child<Detect>(), ezs::child<ConnectAll>()); }
};

/// sync_all: upstream's RepeatForever(auto_connect): a KeepAlive beside a NoFail(ParallelFf) of a KeepAlive and
/// the child, so the child runs again whenever it ends.
struct SyncAll : ezs::Skill<SyncAll> {
  static constexpr std::string_view name = "sync_all";
  constexpr void description() {}
  constexpr auto expand() const {
    using namespace ezs;
    return parallel_ff(child<KeepAlive>(), no_fail(parallel_ff(child<KeepAlive>(), child<AutoConnect>())));
  }
};

/// monitor_turtles (`_expand_on_start`): an UpdateDetector beside one Monitor per name. UpdateDetector's
/// Updated comes from the parent's scope by name (sync_wm produces it before, in synchronize).
struct MonitorTurtles : ezs::Skill<MonitorTurtles> {
  static constexpr std::string_view name = "monitor_turtles";
  EZS_REQUIRED(ezs::xsd::string, Names);
  EZS_OPTIONAL(ezs::xsd::boolean, Updated);  // not upstream: UpdateDetector needs it from this skill's scope
  constexpr void description() {}
  ezs::any_tree expand(const ezs::StartValues& v) const {
    std::vector<ezs::any_tree> children;
    children.emplace_back(ezs::child<UpdateDetector>());
    for (const std::string& turtle : v.each(Names))
      children.emplace_back(ezs::child<Monitor>(ezs::specify<"Name">(turtle)));
    return ezs::parallel_ff(std::move(children));
  }
};

/// synchronize: detect, bring the world model in line, monitor. Upstream names the first child `DetectTurtles`,
/// which no file of the example defines; Detect is the driver that produces the Names the others need.
struct Synchronize : ezs::Skill<Synchronize> {
  static constexpr std::string_view name = "synchronize";
  constexpr void description() {}
  constexpr auto expand() const {
    return ezs::sequence(ezs::child<Detect>(), ezs::child<SyncWM>(), ezs::child<MonitorTurtles>());
  }
};

/// spawn_random: a Spawn at a random place and heading within the ranges. Upstream's ranges are lists ([2.0,
/// 8.0]); here the two values separated by a space. Upstream draws from numpy's global generator; the port from
/// one seeded by the name, so that the same turtle spawns at the same place in every run (runs are
/// reproducible for a seed).
struct SpawnRandom : ezs::Skill<SpawnRandom> {
  static constexpr std::string_view name = "spawn_random";
  EZS_REQUIRED(ezs::xsd::string, Name);
  EZS_OPTIONAL(ezs::xsd::string, RangeX, "2.0 8.0");
  EZS_OPTIONAL(ezs::xsd::string, RangeY, "2.0 8.0");
  EZS_OPTIONAL(ezs::xsd::string, RangeR, "0.0 360.0");
  constexpr void description() {}
  ezs::any_tree expand(const ezs::StartValues& v) const {
    std::seed_seq seed(v[Name].begin(), v[Name].end());
    std::mt19937 random(seed);
    const auto draw = [&](const std::vector<std::string>& range) {
      if (range.size() != 2) throw std::invalid_argument("a range is two numbers, \"low high\"");
      return std::uniform_real_distribution<double>(std::stod(range[0]), std::stod(range[1]))(random);
    };
    const double x = draw(v.each(RangeX)), y = draw(v.each(RangeY)), r = draw(v.each(RangeR));
    return ezs::sequence(ezs::child<Spawn>(ezs::specify<"X">(x), ezs::specify<"Y">(y), ezs::specify<"Rotation">(r)));
  }
};

/// move: command Distance/Duration and Angle/Duration for Duration seconds, then stop, while synchronize keeps
/// the world model in line. Upstream remaps Linear and Angular to keys made unique with `id(self)`, so that two
/// moves do not share a blackboard entry; here each child's specify is its own binding, so there is nothing to
/// share.
struct Move : ezs::Skill<Move> {
  static constexpr std::string_view name = "move";
  EZS_REQUIRED(turtlebot::Turtle, Turtle);
  EZS_REQUIRED(ezs::xsd::float_, Distance, 0.0);
  EZS_REQUIRED(ezs::xsd::float_, Angle, 0.0);
  EZS_OPTIONAL(ezs::xsd::float_, Duration, 1.0);
  constexpr void description() {}
  ezs::any_tree expand(const ezs::StartValues& v) const {
    using namespace ezs;
    const double t = v.number(Duration);
    if (t <= 0) throw std::invalid_argument("Duration must be positive");
    const double linear = v.number(Distance) / t, angular = v.number(Angle) / t;
    return parallel_fs(child<Synchronize>(),
                       sequence(parallel_ff(child<std_lib::Wait>(specify<"Duration">(t)),
                                            child<Command>(specify<"Linear">(linear), specify<"Angular">(angular))),
                                child<Command>(specify<"Linear">(0.0), specify<"Angular">(0.0))));
  }
};

/// patrol: four sides of a square (a 3.0 move, a quarter turn), once or, with Once false, again and again
/// (upstream's Repeat: a KeepAlive beside the path).
struct Patrol : ezs::Skill<Patrol> {
  static constexpr std::string_view name = "patrol";
  EZS_REQUIRED(ezs::xsd::boolean, Once, true);
  EZS_REQUIRED(turtlebot::Turtle, Turtle);
  constexpr void description() {}
  ezs::any_tree expand(const ezs::StartValues& v) const {
    using namespace ezs;
    const auto side = [] {
      return sequence_star(child<Move>(specify<"Distance">(3.0), specify<"Angle">(0.0), specify<"Duration">(2.0)),
                           child<Move>(specify<"Distance">(0.5), specify<"Angle">(90.0)));
    };
    const auto path = sequence_star(side(), side(), side(), side());
    if (v.flag(Once)) return sequence(path);
    return sequence(parallel_ff(child<KeepAlive>(), path));
  }
};

/// follow: steer Turtle towards Target (the linear gain half the angular one) while synchronize runs. Upstream
/// runs the controllers beside Command, in a ParallelFf, and passes the velocities through the blackboard (keys
/// made unique with `id(self)`) while all three run. ezskiros passes an output to the siblings after the one
/// that produced it, when they start, and the launch check rejects upstream's arrangement: Command's Linear
/// and Angular have no source (unprovided-parameter). The port puts the controllers before Command in a
/// sequence: Command starts with the velocities they computed. Not upstream's behaviour, where the velocities
/// change as Command runs: ezskiros has no values that flow between running siblings.
struct Follow : ezs::Skill<Follow> {
  static constexpr std::string_view name = "follow";
  EZS_REQUIRED(turtlebot::Turtle, Turtle);
  EZS_REQUIRED(turtlebot::Turtle, Target);
  EZS_OPTIONAL(ezs::xsd::float_, Gain);
  constexpr void description() {}
  ezs::any_tree expand(const ezs::StartValues& v) const {
    using namespace ezs;
    const double gain = v.number(Gain);
    return parallel_ff(child<Synchronize>(),
                       sequence(child<LinearController>(specify<"Gain">(0.5 * gain)),
                                child<AngularController>(specify<"Gain">(gain)), child<Command>()));
  }
};

/// orbit: two turtles follow each other, with different gains, for 10000 s.
struct Orbit : ezs::Skill<Orbit> {
  static constexpr std::string_view name = "orbit";
  EZS_REQUIRED(turtlebot::Turtle, Turtle1);
  EZS_REQUIRED(turtlebot::Turtle, Turtle2);
  constexpr void description() {}
  constexpr auto expand() const {
    using namespace ezs;
    return parallel_fs(child<Follow>(specify<"Gain">(1.0), remap<"Turtle">(Turtle1), remap<"Target">(Turtle2)),
                       child<Follow>(specify<"Gain">(2.0), remap<"Turtle">(Turtle2), remap<"Target">(Turtle1)),
                       child<std_lib::Wait>(specify<"Duration">(10000.0)));
  }
};

}  // namespace port::turtlesim_example
