// The sequence-restart warning (sequence_restarts.cpp): a child of a reactive sequence that fails when the
// sequence starts it again. Exact messages, at the child's line; the run that shows it is test_executor.cpp's.
#include <doctest/doctest.h>

#include <ezskiros/ezskiros.hpp>
#include <ezskiros/library/registry.hpp>
#include <ezskiros/onto/skiros.hpp>

#include "ezskiros/runtime/sequence_restarts.hpp"
#include "tree_warning_fixtures.hpp"

namespace {

using travel::Arrive;
using travel::AwayFrom;
using travel::Leave;

// In a reactive sequence, leave starts again on every tick arrive still runs, where the robot is no longer at
// From: it fails (docs/processors.md#sequence). Under a retry as well. Not when it is the last child.
constexpr unsigned kCommuteLine = __LINE__ + 8;  // the first child<Leave>
struct Commute : ezs::Skill<Commute> {
  static constexpr std::string_view name = "commute";
  EZS_REQUIRED(cora::Robot, Robot);
  EZS_REQUIRED(skiros::Location, Start);
  EZS_REQUIRED(skiros::Location, Target);
  constexpr void description() {}
  constexpr auto expand() const {
    return ezs::sequence(ezs::child<Leave>(ezs::remap<"From">(Start)),
                         ezs::retry_on_fail(2, ezs::child<Leave>(ezs::remap<"From">(Start))),
                         ezs::child<Arrive>(ezs::remap<"To">(Target)), ezs::child<Leave>(ezs::remap<"From">(Target)));
  }
};
// The check starts again while leave runs, after arrive put the robot at Target.
constexpr unsigned kApproachLine = __LINE__ + 8;  // the child<AwayFrom>
struct Approach : ezs::Skill<Approach> {
  static constexpr std::string_view name = "approach";
  EZS_REQUIRED(cora::Robot, Robot);
  EZS_REQUIRED(skiros::Location, Start);
  EZS_REQUIRED(skiros::Location, Target);
  constexpr void description() {}
  constexpr auto expand() const {
    return ezs::sequence(ezs::child<AwayFrom>(ezs::remap<"Place">(Target)),
                         ezs::child<Arrive>(ezs::remap<"To">(Target)), ezs::child<Leave>(ezs::remap<"From">(Start)));
  }
};
// The same with the moves in a sequence_star: arrive has put the robot at Target while leave runs.
constexpr unsigned kInStepsLine = __LINE__ + 9;  // the child<AwayFrom>
struct ApproachInSteps : ezs::Skill<ApproachInSteps> {
  static constexpr std::string_view name = "approach_in_steps";
  EZS_REQUIRED(cora::Robot, Robot);
  EZS_REQUIRED(skiros::Location, Start);
  EZS_REQUIRED(skiros::Location, Target);
  constexpr void description() {}
  constexpr auto expand() const {
    return ezs::sequence(
        ezs::child<AwayFrom>(ezs::remap<"Place">(Target)),
        ezs::sequence_star(ezs::child<Arrive>(ezs::remap<"To">(Target)), ezs::child<Leave>(ezs::remap<"From">(Start))));
  }
};
// Data values compare as values: the later skill's -0.0 is the check's 0.0.
struct AtOrigin : ezs::Skill<AtOrigin> {
  static constexpr std::string_view name = "at_origin";
  EZS_REQUIRED(cora::Robot, Robot);
  constexpr void description() { pre += Robot.PositionX() == 0.0; }
};
struct Shift : ezs::Skill<Shift> {
  static constexpr std::string_view name = "shift";
  EZS_REQUIRED(cora::Robot, Robot);
  constexpr void description() { post += Robot.PositionX() != -0.0; }
};
constexpr unsigned kShiftLine = __LINE__ + 6;  // the child<AtOrigin>
struct ShiftAway : ezs::Skill<ShiftAway> {
  static constexpr std::string_view name = "shift_away";
  EZS_REQUIRED(cora::Robot, Robot);
  constexpr void description() {}
  constexpr auto expand() const {
    return ezs::sequence(ezs::child<AtOrigin>(), ezs::child<Shift>(), ezs::child<AtOrigin>());
  }
};
// A nested processor started again starts with its first skill, which finds what the child left standing: the
// check, after the child's last arrive; leave, whose own post-condition nothing after it in the sequence_star
// undoes; the check again, after a parallel_ff's arrive.
constexpr unsigned kRoundTripLine = __LINE__ + 9;  // the first child<AwayFrom>
struct RoundTrip : ezs::Skill<RoundTrip> {
  static constexpr std::string_view name = "round_trip";
  EZS_REQUIRED(cora::Robot, Robot);
  EZS_REQUIRED(skiros::Location, Start);
  EZS_REQUIRED(skiros::Location, Target);
  constexpr void description() {}
  constexpr auto expand() const {
    return ezs::sequence(
        ezs::sequence(ezs::child<AwayFrom>(ezs::remap<"Place">(Start)), ezs::child<Arrive>(ezs::remap<"To">(Target)),
                      ezs::child<Arrive>(ezs::remap<"To">(Start))),
        ezs::retry_on_fail(1, ezs::sequence_star(ezs::child<Leave>(ezs::remap<"From">(Start)),
                                                 ezs::child<Arrive>(ezs::remap<"To">(Target)))),
        ezs::sequence(ezs::child<AwayFrom>(ezs::remap<"Place">(Target)),
                      ezs::parallel_ff(ezs::child<Arrive>(ezs::remap<"To">(Target)),
                                       ezs::child<Leave>(ezs::remap<"From">(Start)))),
        ezs::child<Arrive>(ezs::remap<"To">(Start)));
  }
};
// Nothing to warn about: a sequence_star does not start its finished children again; a retry under a parallel
// with another child is not followed (the sibling may undo what leave did between the starts); a nested
// processor whose later skill puts back what its first needs, or may have undone it (a selector's child); a selector,
// which tries its next child; arrive needs nothing; a later child's post-condition about another location, or the
// last child's, contradicts no earlier child as it starts again. Nor, as the rule stands, does a skill of a
// parallel that is the last child (which of its children finishes last is known only when they run).
struct Wander : ezs::Skill<Wander> {
  static constexpr std::string_view name = "wander";
  EZS_REQUIRED(cora::Robot, Robot);
  EZS_REQUIRED(skiros::Location, Start);
  EZS_REQUIRED(skiros::Location, Target);
  constexpr void description() {}
  constexpr auto expand() const {
    return ezs::sequence(
        ezs::sequence_star(ezs::child<Leave>(ezs::remap<"From">(Start)), ezs::child<Arrive>(ezs::remap<"To">(Start))),
        ezs::parallel_ff(ezs::sequence(ezs::retry_on_fail(1, ezs::child<Leave>(ezs::remap<"From">(Target))),
                                       ezs::child<Arrive>(ezs::remap<"To">(Start))),
                         ezs::child<Arrive>(ezs::remap<"To">(Target))),
        ezs::sequence_star(
            ezs::child<AwayFrom>(ezs::remap<"Place">(Start)),
            ezs::selector(ezs::child<Arrive>(ezs::remap<"To">(Start)), ezs::child<Arrive>(ezs::remap<"To">(Target)))),
        ezs::selector(ezs::child<Leave>(ezs::remap<"From">(Start)), ezs::child<Arrive>(ezs::remap<"To">(Target))),
        ezs::child<Arrive>(ezs::remap<"To">(Target)),
        ezs::sequence(ezs::child<AwayFrom>(ezs::remap<"Place">(Target)),
                      ezs::parallel_ff(ezs::child<Arrive>(ezs::remap<"To">(Target)),
                                       ezs::child<Leave>(ezs::remap<"From">(Start)))));
  }
};

// sequence-rerun: the arrive and the leave-and-come-back act, and nothing posted makes them fail when started
// again: they do their work again. The guard does not act; the last child is not started again.
constexpr unsigned kShuttleLine = __LINE__ + 10;  // the first child<Arrive>
struct Shuttle : ezs::Skill<Shuttle> {
  static constexpr std::string_view name = "shuttle";
  EZS_REQUIRED(cora::Robot, Robot);
  EZS_REQUIRED(skiros::Location, Start);
  EZS_REQUIRED(skiros::Location, Target);
  EZS_REQUIRED(skiros::Location, Elsewhere);
  constexpr void description() {}
  constexpr auto expand() const {
    return ezs::sequence(
        ezs::child<Arrive>(ezs::remap<"To">(Target)),
        ezs::sequence_star(ezs::child<Leave>(ezs::remap<"From">(Start)), ezs::child<Arrive>(ezs::remap<"To">(Start))),
        ezs::child<AwayFrom>(ezs::remap<"Place">(Elsewhere)), ezs::child<Arrive>(ezs::remap<"To">(Target)));
  }
};

/// The warnings of code `code` (each of them, with an empty code).
std::vector<std::string> warnings(const ezs::runtime::SkillRegistry& registry, const ezs::runtime::Task* task = nullptr,
                                  const std::string& code = "sequence-restart") {
  std::vector<std::string> out;
  for (std::string& w : ezs_test::tree_warnings(registry, task, ezs::runtime::check_sequence_restarts))
    if (w.starts_with(code)) out.push_back(std::move(w));
  return out;
}

const std::string here = __FILE__;

}  // namespace

TEST_CASE("sequence-restart: a child of a reactive sequence that needs the opposite of what it posts") {
  ezs::runtime::SkillRegistry registry;
  registry.add<Leave>();
  registry.add<Arrive>();
  registry.add<AwayFrom>();
  registry.add<Commute>();
  registry.add<Approach>();
  registry.add<ApproachInSteps>();
  registry.add<RoundTrip>();
  registry.add<Wander>();
  const std::string needs =
      "' is started again on every tick a later child of its sequence still runs (a sequence "
      "is reactive), and needs Robot.skiros:at(From) where its post-condition is "
      "~Robot.skiros:at(From): started again, it fails. For one action after another, use "
      "sequence_star";
  // Skills in name order, then the task. The task's own sequence, at the line of the task file's skill element,
  // its elements compared as written: the away_from of line 5 is contradicted by the last child only.
  const ezs::runtime::Task task = ezs::runtime::read_task_text(
      "<task name=\"errand\">\n<sequence>\n<skill type=\"leave\" Robot=\"cora:Robot-1\" From=\"skiros:Location-2\"/>\n"
      "<skill type=\"away_from\" Robot=\"cora:Robot-1\" Place=\"skiros:Location-3\"/>\n"
      "<skill type=\"away_from\" Robot=\"cora:Robot-1\" Place=\"skiros:Location-4\"/>\n"
      "<skill type=\"arrive\" Robot=\"cora:Robot-1\" To=\"skiros:Location-3\"/>\n"
      "<skill type=\"arrive\" Robot=\"cora:Robot-1\" To=\"skiros:Location-4\"/>\n</sequence>\n</task>\n",
      "errand.xml");
  const std::string after_arrive =
      "' is started again on every tick a later child of its sequence still runs (a "
      "sequence is reactive), and needs ~Robot.skiros:at(Place) where the later skill "
      "'arrive' (line ";
  const std::string posts =
      ") posts Robot.skiros:at(To): started again, it fails. For one action after another, "
      "use sequence_star";
  // A nested processor started again: the skill it starts with.
  const auto begins = [](const std::string& kind) {
    return "', with which a " + kind +
           " child of a sequence begins, is started again with it on every tick a later child of the sequence still "
           "runs (a sequence is reactive), and needs ";
  };
  const std::string fails = ": started again, it fails. For one action after another, use sequence_star";
  CHECK(warnings(registry, &task) ==
        std::vector<std::string>{
            "sequence-restart " + here + ":" + std::to_string(kApproachLine) +
                ": compound skill 'approach': 'away_from" + after_arrive + std::to_string(kApproachLine + 1) + posts,
            "sequence-restart " + here + ":" + std::to_string(kInStepsLine) +
                ": compound skill 'approach_in_steps': 'away_from" + after_arrive + std::to_string(kInStepsLine + 1) +
                posts,
            "sequence-restart " + here + ":" + std::to_string(kCommuteLine) + ": compound skill 'commute': 'leave" +
                needs,
            "sequence-restart " + here + ":" + std::to_string(kCommuteLine + 1) + ": compound skill 'commute': 'leave" +
                needs,
            "sequence-restart " + here + ":" + std::to_string(kRoundTripLine) + ": compound skill 'round_trip': " +
                "'away_from" + begins("sequence") + "~Robot.skiros:at(Place) where 'arrive' (line " +
                std::to_string(kRoundTripLine + 1) + "), after it in the sequence, posts Robot.skiros:at(To)" + fails,
            "sequence-restart " + here + ":" + std::to_string(kRoundTripLine + 2) +
                ": compound skill 'round_trip': " + "'leave" + begins("retry_on_fail") +
                "Robot.skiros:at(From) where its post-condition is " + "~Robot.skiros:at(From)" + fails,
            "sequence-restart " + here + ":" + std::to_string(kRoundTripLine + 4) + ": compound skill 'round_trip': " +
                "'away_from" + begins("sequence") + "~Robot.skiros:at(Place) where 'arrive' (line " +
                std::to_string(kRoundTripLine + 5) + "), after it in the sequence, posts Robot.skiros:at(To)" + fails,
            "sequence-restart errand.xml:3: task 'errand': 'leave" + needs,
            "sequence-restart errand.xml:4: task 'errand': 'away_from" + after_arrive + "6" + posts});
}

TEST_CASE("sequence-restart: a datum's value compares as a value, -0.0 as 0.0") {
  ezs::runtime::SkillRegistry registry;
  registry.add<AtOrigin>();
  registry.add<Shift>();
  registry.add<ShiftAway>();
  CHECK(warnings(registry) ==
        std::vector<std::string>{"sequence-restart " + here + ":" + std::to_string(kShiftLine) +
                                 ": compound skill 'shift_away': 'at_origin' is started again on every tick a later "
                                 "child of its sequence still runs (a sequence is reactive), and needs "
                                 "Robot.skiros:PositionX() == 0 where the later skill 'shift' (line " +
                                 std::to_string(kShiftLine) +
                                 ") posts Robot.skiros:PositionX() != -0: started "
                                 "again, it fails. For one action after another, use sequence_star"});
}

TEST_CASE("sequence-restart, sequence-rerun: the library's skills raise neither") {
  CHECK(warnings(ezs::library::registry(), nullptr, "").empty());
}

TEST_CASE("sequence-restart: an element the skill grounds again is compared only where no other can be found") {
  // The library's pick infers ObjectLocation, the location that contains the object, each time it starts. Started
  // again with the pick of a sequence_star, it finds none (the object is in the gripper) and fails; after place,
  // it finds the placing location (place posts that it contains the object) and picks again (no warning here).
  const std::string pick = "<skill type=\"pick\" Object=\"skiros:Product-9\" Gripper=\"rparts:GripperEffector-5\"/>\n";
  const std::string place =
      "<skill type=\"place\" Object=\"skiros:Product-9\" Gripper=\"rparts:GripperEffector-5\" "
      "PlacingLocation=\"skiros:TableSpot-7\"/>\n";
  const ezs::runtime::Task task =
      ezs::runtime::read_task_text("<task name=\"t\">\n<sequence>\n<sequence_star>\n" + pick + "</sequence_star>\n" +
                                       place + "</sequence>\n</task>\n",
                                   "t.xml");
  CHECK(warnings(ezs::library::registry(), &task, "") ==
        std::vector<std::string>{
            "sequence-restart t.xml:4: task 't': 'pick', with which a sequence_star child of a sequence begins, is "
            "started again with it on every tick a later child of the sequence still runs (a sequence is reactive), "
            "and needs ObjectLocation.skiros:contain(Object) where its post-condition is "
            "~ObjectLocation.skiros:contain(Object): started again, it fails. For one action after another, use "
            "sequence_star"});
  const auto picks_again = [&](const std::string& code) {
    const ezs::runtime::Task task =
        ezs::runtime::read_task_text("<task name=\"t\">\n<sequence>\n<sequence_star>\n" + pick + place +
                                         "</sequence_star>\n" + pick + "</sequence>\n</task>\n",
                                     "t.xml");
    return warnings(ezs::library::registry(), &task, code);
  };
  CHECK(picks_again("sequence-restart").empty());
  CHECK(picks_again("sequence-rerun") ==
        std::vector<std::string>{
            "sequence-rerun t.xml:4: task 't': 'pick', with which a sequence_star child of a sequence begins, is "
            "started again with it on every tick a later child of the sequence still runs (a sequence is reactive), "
            "and nothing posted makes it fail: the child does its work again each time ('pick' (line 4) posts "
            "Gripper.skiros:contain(Object)); where that takes more than a tick, the later child is preempted. For "
            "one action after another, use sequence_star"});
}

TEST_CASE("sequence-rerun: a child that acts, started again where nothing makes it fail, does its work again") {
  ezs::runtime::SkillRegistry registry;
  registry.add<Leave>();
  registry.add<Arrive>();
  registry.add<AwayFrom>();
  registry.add<Shuttle>();
  const std::string again = " still runs (a sequence is reactive), and nothing posted makes it fail: ";
  const std::string preempted =
      "; where that takes more than a tick, the later child is preempted. For one action after another, use "
      "sequence_star";
  CHECK(warnings(registry, nullptr, "") ==
        std::vector<std::string>{
            "sequence-rerun " + here + ":" + std::to_string(kShuttleLine) +
                ": compound skill 'shuttle': 'arrive' is started again on every tick a later child of its sequence" +
                again + "it does its work again each time (it posts Robot.skiros:at(To))" + preempted,
            "sequence-rerun " + here + ":" + std::to_string(kShuttleLine + 1) +
                ": compound skill 'shuttle': 'leave', with which a sequence_star child of a sequence begins, is "
                "started again with it on every tick a later child of the sequence" +
                again + "the child does its work again each time ('leave' (line " + std::to_string(kShuttleLine + 1) +
                ") posts ~Robot.skiros:at(From))" + preempted});
}
