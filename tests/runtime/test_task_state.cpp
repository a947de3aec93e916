// The task's state followed from the scene (task_state_checks.cpp): a skill whose pre-condition over the elements
// the task binds does not hold in the scene, and that nothing the task runs before it can have made true.
#include <doctest/doctest.h>

#include <ezskiros/library/pick_place.hpp>

#include "ezskiros/ontology/limits.hpp"

#include "launch_fixture.hpp"
#include "take_skill.hpp"

using ezs::runtime::Severity;
using ezs_test::demo_scene;
using ezs_test::replaced;
using ezs_test::run_checks;

namespace {

std::string pick(const std::string& object, const std::string& gripper = "rparts:GripperEffector-5") {
  return "<skill type=\"pick\" Object=\"" + object + "\" Gripper=\"" + gripper + "\"/>";
}
std::string place(const std::string& object, const std::string& gripper = "rparts:GripperEffector-5") {
  return "<skill type=\"place\" Object=\"" + object + "\" Gripper=\"" + gripper +
         "\" PlacingLocation=\"skiros:TableSpot-7\"/>";
}
/// A task of one processor over `children`, each on a line of its own: the first child is on line 3.
std::string task(const std::string& processor, const std::vector<std::string>& children) {
  std::string t = "<task name=\"t\">\n<" + processor + ">\n";
  for (const auto& c : children) t += c + "\n";
  return t + "</" + processor + ">\n</task>\n";
}

// A second cup on spot_a, with the poses a pick grounds.
const std::string kSecondCup =
    "\nskiros:TableSpot-6 skiros:contain skiros:Product-20 .\n"
    "skiros:Product-20 a skiros:Product, owl:NamedIndividual ;\n    rdfs:label \"cup2\" ;\n"
    "    skiros:Shape \"cylinder\" ; skiros:SizeX \"0.06\"^^xsd:float ; skiros:SizeY \"0.06\"^^xsd:float ;\n"
    "    skiros:SizeZ \"0.1\"^^xsd:float ; skiros:Weight \"0.2\"^^xsd:float ;\n"
    "    skiros:PositionX \"0.45\"^^xsd:float ; skiros:PositionY \"0.2\"^^xsd:float ; skiros:PositionZ "
    "\"0.05\"^^xsd:float ;\n"
    "    skiros:hasA skiros:GraspingPose-21, skiros:ApproachPose-22 .\n"
    "skiros:GraspingPose-21 a skiros:GraspingPose, owl:NamedIndividual ;\n"
    "    skiros:BaseFrameId \"skiros:Product-20\"^^xsd:string ; skiros:PositionZ \"0.02\"^^xsd:float .\n"
    "skiros:ApproachPose-22 a skiros:ApproachPose, owl:NamedIndividual ;\n"
    "    skiros:BaseFrameId \"skiros:Product-20\"^^xsd:string ; skiros:PositionZ \"0.2\"^^xsd:float .\n";

const std::string kPlaceHolding =
    "skill 'place': pre-condition Gripper.skiros:contain(Object) (line 63) does not hold in the scene (Gripper is "
    "rparts:GripperEffector-5, Object is ";

std::size_t count(const ezs_test::LaunchRun& r, const std::string& code) {
  std::size_t n = 0;
  for (const auto& p : r.report.problems) n += p.code == code ? 1 : 0;
  return n;
}

/// A compound whose children are in the wrong order: it places before it picks.
struct PlaceThenPick : ezs::Skill<PlaceThenPick> {
  static constexpr std::string_view name = "place_then_pick";
  EZS_REQUIRED(skiros::Product, Object);
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Location, Target);
  constexpr void description() {}
  constexpr auto expand() const {
    return ezs::sequence_star(ezs::child<ezs::library::Place>(ezs::remap<"PlacingLocation">(Target)),
                              ezs::child<ezs::library::Pick>());
  }
};
EZS_SKILL_CHECK(PlaceThenPick);

}  // namespace

TEST_CASE("task state: a place that nothing before it gave the cup to the gripper: an error, at its line") {
  const auto r = run_checks(demo_scene(), task("sequence_star", {place("skiros:Product-9"), pick("skiros:Product-9")}),
                            "place_first");
  const auto& p = r.only("unmet-pre-condition");
  CHECK(p.severity == Severity::error);
  CHECK(p.file == r.task_file);
  CHECK(p.line == 3);
  CHECK(p.message == kPlaceHolding + "skiros:Product-9), and no skill starts before it: the task fails as it starts");
  CHECK(r.report.problems.size() == 1);
}

TEST_CASE("task state: a place of a cup no earlier skill acted on: a warning") {
  // Pick the first cup, place the second: the pick acts on the gripper and the first cup only.
  const auto r = run_checks(demo_scene() + kSecondCup,
                            task("sequence_star", {pick("skiros:Product-9"), place("skiros:Product-20")}), "other_cup");
  const auto& p = r.only("unmet-pre-condition");
  CHECK(p.severity == Severity::warning);
  CHECK(p.line == 4);
  CHECK(p.message == kPlaceHolding +
                         "skiros:Product-20), and no skill the task runs before it acts on both: it would fail as it "
                         "starts");
  CHECK(r.report.problems.size() == 1);
  // The same, after the first cup's place: the second cup was still never picked.
  const auto later = run_checks(
      demo_scene() + kSecondCup,
      task("sequence_star", {pick("skiros:Product-9"), place("skiros:Product-9"), place("skiros:Product-20")}),
      "other_cup_later");
  CHECK(later.only("unmet-pre-condition").line == 5);
}

TEST_CASE("task state: each cup picked before it is placed is clean") {
  const auto r = run_checks(demo_scene() + kSecondCup,
                            task("sequence_star", {pick("skiros:Product-9"), place("skiros:Product-9"),
                                                   pick("skiros:Product-20"), place("skiros:Product-20")}),
                            "both_cups");
  CHECK(ezs::runtime::format_text(r.report) == "0 error(s), 0 warning(s)\n");
}

TEST_CASE("task state: the launch keeps the skills the task starts, in order, with the values it knows") {
  const auto r =
      run_checks(demo_scene(), task("sequence_star", {pick("skiros:Product-9"), place("skiros:Product-9")}), "started");
  REQUIRE(r.report.problems.empty());
  // Each at its task line, with the values the task gives (as CURIEs here); the children's lines in pick_place.hpp as
  // L.
  const auto curie = [](std::string iri) {
    for (const auto& [ns, prefix] :
         {std::pair<std::string, std::string>{"http://rvmi.aau.dk/ontologies/skiros.owl#", "skiros:"},
          {"http://www.inf.ufrgs.br/phi-group/ontologies/RParts.owl#", "rparts:"}})
      if (iri.rfind(ns, 0) == 0) return prefix + iri.substr(ns.size());
    return iri;
  };
  std::string listed;
  for (const ezs::runtime::StartedSkill& s : r.started.skills) {
    std::string who = s.who;
    for (auto at = who.find("(line "); at != std::string::npos; at = who.find("(line ", at + 1))
      who.replace(at + 6, who.find(')', at) - at - 6, "L");
    listed += std::to_string(s.line) + " " + who + ":";
    for (std::size_t p = 0; p < s.known.size(); ++p)
      if (!s.known[p].empty()) listed += " " + std::string(s.skill->params[p].name) + "=" + curie(s.known[p]);
    listed += "\n";
  }
  // Each skill on the same values once, where it first starts: the move_arm children know no value at launch (their
  // targets are grounded as their parents start), and place opens the gripper pick opened.
  CHECK(listed ==
        "3 skill 'pick': Object=skiros:Product-9 Gripper=rparts:GripperEffector-5\n"
        "3 skill 'pick', its child 'gripper_open' (line L): Gripper=rparts:GripperEffector-5\n"
        "3 skill 'pick', its child 'move_arm' (line L):\n"
        "3 skill 'pick', its child 'gripper_close' (line L): Gripper=rparts:GripperEffector-5 Object=skiros:Product-9\n"
        "3 skill 'pick', its child 'wm_move_object' (line L): TargetLocation=rparts:GripperEffector-5 "
        "Object=skiros:Product-9\n"
        "4 skill 'place': PlacingLocation=skiros:TableSpot-7 Object=skiros:Product-9 Gripper=rparts:GripperEffector-5\n"
        "4 skill 'place', its child 'wm_move_object' (line L): StartLocation=rparts:GripperEffector-5 "
        "TargetLocation=skiros:TableSpot-7 Object=skiros:Product-9\n");
  CHECK_FALSE(r.started.cut);
  // The records are the registry's: the first is the library's pick.
  CHECK(r.started.skills.front().skill == &ezs::skill_info_v<ezs::library::Pick>);
}

TEST_CASE("task state: the launch keeps at most the limit of skills the task starts, and marks that it cut them") {
  // 3,400 picks, each of its own cup: pick, its gripper_close and its wm_move_object each on values of their own.
  constexpr int kCups = 3400;
  std::string scene = demo_scene();
  std::vector<std::string> picks;
  for (int i = 0; i < kCups; ++i) {
    scene += "skiros:Product-" + std::to_string(100000 + i) + " a skiros:Product .\n";
    picks.push_back(pick("skiros:Product-" + std::to_string(100000 + i)));
  }
  const auto r = run_checks(scene, task("sequence_star", picks), "started_cut");
  CHECK(r.started.skills.size() == ezs::ontology::limits::started_skills);
  CHECK(r.started.cut);
  CHECK(r.started.skills.back().line < 3 + kCups - 1);  // not the last pick's
}

TEST_CASE("task state: a task parameter is the element it names") {
  const std::string t =
      "<task name=\"t\">\n<param name=\"Cup\" type=\"skiros:Product\" value=\"skiros:Product-9\"/>\n<sequence>\n" +
      place("$Cup") + "\n</sequence>\n</task>\n";
  const auto r = run_checks(demo_scene(), t, "param");
  CHECK(r.only("unmet-pre-condition").message ==
        kPlaceHolding + "skiros:Product-9), and no skill starts before it: the task fails as it starts");
  CHECK(r.only("unmet-pre-condition").line == 4);
}

TEST_CASE("task state: under processors whose failure fails the task, and not under the others") {
  // Failing as it starts fails a sequence, a parallel_ff and a retry_on_fail (every attempt the same way).
  for (const std::string processor : {"sequence", "parallel_ff", "retry_on_fail n=\"2\""}) {
    CAPTURE(processor);
    std::string t = task(processor, {place("skiros:Product-9")});
    if (processor.rfind("retry", 0) == 0) t = replaced(t, "</retry_on_fail n=\"2\">", "</retry_on_fail>");
    const auto r = run_checks(demo_scene(), t, "fails");
    CHECK(r.only("unmet-pre-condition").severity == Severity::error);
  }
  // A selector tries its next alternative, a no_fail goes on, a parallel_fs may end with another child: a
  // pre-condition there is a choice the task makes at run time.
  for (const std::string processor : {"selector", "selector_star", "parallel_fs"}) {
    CAPTURE(processor);
    const auto r =
        run_checks(demo_scene(), task(processor, {place("skiros:Product-9"), pick("skiros:Product-9")}), "recovers");
    CHECK(count(r, "unmet-pre-condition") == 0);
  }
  const auto no_fail = run_checks(demo_scene(), task("no_fail", {place("skiros:Product-9")}), "no_fail");
  CHECK(count(no_fail, "unmet-pre-condition") == 0);
  // Nor below such a processor, in a sequence of its own.
  const auto nested = run_checks(
      demo_scene(),
      task("selector",
           {"<sequence_star>\n" + place("skiros:Product-9") + "\n</sequence_star>", pick("skiros:Product-9")}),
      "nested");
  CHECK(count(nested, "unmet-pre-condition") == 0);
}

TEST_CASE("task state: a skill in a processor that cannot recover, after a selector, knows what the selector ran") {
  // The selector's pick may have run: the place after it is clean.
  const auto r = run_checks(
      demo_scene(),
      task("sequence_star", {"<selector>\n" + pick("skiros:Product-9") + "\n</selector>", place("skiros:Product-9")}),
      "after_selector");
  CHECK(count(r, "unmet-pre-condition") == 0);
}

TEST_CASE("task state: a data value, and a skill that acts on its element") {
  // The gripper is full in this scene: gripper_close needs it empty.
  const std::string full = replaced(demo_scene(), "skiros:ContainerState \"Empty\"", "skiros:ContainerState \"Full\"");
  const std::string close =
      "<skill type=\"gripper_close\" Gripper=\"rparts:GripperEffector-5\" Object=\"skiros:Product-9\"/>";
  const auto r = run_checks(full, task("sequence_star", {close}), "close_full");
  const auto& p = r.only("unmet-pre-condition");
  CHECK(p.message ==
        "skill 'gripper_close': pre-condition Gripper.skiros:ContainerState() == \"Empty\" (line 31) does not hold in "
        "the scene (Gripper is rparts:GripperEffector-5), and no skill starts before it: the task fails as it starts");
  // gripper_open first acts on the gripper (its post-condition empties it).
  const auto opened = run_checks(
      full, task("sequence_star", {"<skill type=\"gripper_open\" Gripper=\"rparts:GripperEffector-5\"/>", close}),
      "close_after_open");
  CHECK(count(opened, "unmet-pre-condition") == 0);
}

TEST_CASE("task state: a primitive without post-conditions acts on its parameters") {
  // wm_move_object, a primitive with no post-condition, moves the cup into the gripper: the place after it is
  // clean, because it acts on both.
  const std::string move =
      "<skill type=\"wm_move_object\" StartLocation=\"skiros:TableSpot-6\" TargetLocation=\"rparts:GripperEffector-5\" "
      "Object=\"skiros:Product-9\"/>";
  const auto r = run_checks(demo_scene(), task("sequence_star", {move, place("skiros:Product-9")}), "moved");
  CHECK(count(r, "unmet-pre-condition") == 0);
  // Moving the other cup does not give this one to the gripper.
  const auto other = run_checks(
      demo_scene() + kSecondCup,
      task("sequence_star", {replaced(move, "Product-9", "Product-20"), place("skiros:Product-9")}), "moved_other");
  CHECK(other.only("unmet-pre-condition").severity == Severity::warning);
}

TEST_CASE("task state: a compound's tree acts on what its children are bound to, by name or remap") {
  // pick_and_place's pick and place take the Object and Gripper by name: the cup it moved is the one it names.
  const auto both = [](const std::string& cup) {
    return "<skill type=\"pick_and_place\" Object=\"" + cup +
           "\" Gripper=\"rparts:GripperEffector-5\" Target=\"skiros:TableSpot-7\"/>";
  };
  const auto same =
      run_checks(demo_scene(), task("sequence_star", {both("skiros:Product-9"), pick("skiros:Product-9")}), "pp_same");
  CHECK(count(same, "unmet-pre-condition") == 0);
  const auto other =
      run_checks(demo_scene() + kSecondCup,
                 task("sequence_star", {both("skiros:Product-20"), place("skiros:Product-9")}), "pp_other");
  CHECK(other.only("unmet-pre-condition").message ==
        kPlaceHolding +
            "skiros:Product-9), and no skill the task runs before it acts on both: it would fail as it starts");
}

TEST_CASE("task state: past the limit of pairs, the later skills are not followed, and a note says from where") {
  // 25,000 picks, each of a cup of its own (9 new pairs each: over 200,000), then a place of a cup none picked.
  std::string scene = demo_scene(), children;
  for (int i = 0; i < 25000; ++i) {
    const std::string cup = "skiros:Product-" + std::to_string(1000 + i);
    scene += cup + " a skiros:Product .\n";
    children += pick(cup) + "\n";
  }
  const std::string t =
      "<task name=\"t\">\n<sequence_star>\n" + children + place("skiros:Product-9") + "\n</sequence_star>\n</task>\n";
  const auto r = run_checks(scene, t, "cut");
  CHECK(count(r, "unmet-pre-condition") == 0);
  REQUIRE(r.report.notes.size() == 1);
  const std::string& note = r.report.notes[0];
  const std::string head = "the task's state is followed up to " + r.task_file + ":";
  CHECK(note.rfind(head, 0) == 0);
  CHECK(note.substr(note.find(": its skills")) ==
        ": its skills act on more than 200000 pairs of elements; those from there on are not checked for "
        "unmet-pre-condition (the limit is 200000 (docs/hardening.md, \"Limits\"))");
  // The line is a pick's: the first whose pairs do not fit. The first pick counts 16 (its gripper_open and its
  // moves too, which the later picks repeat), each later one 9: 16 + 9 x 22,220 fit, the 22,222nd does not.
  CHECK(std::stoi(note.substr(head.size())) == 3 + 22221);
  // Fewer picks: the place is followed, and warned about.
  const auto fewer = run_checks(demo_scene() + "skiros:Product-1000 a skiros:Product .\n",
                                "<task name=\"t\">\n<sequence_star>\n" + pick("skiros:Product-1000") + "\n" +
                                    place("skiros:Product-9") + "\n</sequence_star>\n</task>\n",
                                "not_cut");
  CHECK(fewer.only("unmet-pre-condition").severity == Severity::warning);
  CHECK(fewer.report.notes.empty());
}

TEST_CASE("task state: a compound's tree is followed child by child, each reported at the task's line") {
  ezs::runtime::SkillRegistry skills = ezs::library::registry();
  skills.add<PlaceThenPick>();
  const std::string call =
      "<skill type=\"place_then_pick\" Object=\"skiros:Product-9\" Gripper=\"rparts:GripperEffector-5\" "
      "Target=\"skiros:TableSpot-7\"/>";
  const auto r = run_checks(demo_scene(), task("sequence_star", {call}), "place_then_pick", {}, &skills);
  const auto& p = r.only("unmet-pre-condition");
  CHECK(p.severity == Severity::error);
  CHECK(p.line == 3);
  const std::string head = "skill 'place_then_pick', its child 'place' (line ";
  REQUIRE(p.message.rfind(head, 0) == 0);
  CHECK(std::stoi(p.message.substr(head.size())) > 0);
  CHECK(p.message.substr(p.message.find("): pre-condition")) ==
        "): pre-condition Gripper.skiros:contain(Object) (line 63) does not hold in the scene (Gripper is "
        "rparts:GripperEffector-5, Object is skiros:Product-9), and no skill starts before it: the task fails as it "
        "starts");
  // After a pick of the same cup, its place is clean.
  const auto after = run_checks(demo_scene(), task("sequence_star", {pick("skiros:Product-9"), call}),
                                "pick_place_then_pick", {}, &skills);
  CHECK(count(after, "unmet-pre-condition") == 0);
}

TEST_CASE("task state: a negated pre-condition the scene contradicts") {
  ezs::runtime::SkillRegistry skills = ezs::library::registry();
  skills.add<ezs_test::Take>(/*implemented=*/true);
  // The scene has the gripper already holding the cup.
  const std::string holding = demo_scene() + "\nrparts:GripperEffector-5 skiros:contain skiros:Product-9 .\n";
  const std::string take = "<skill type=\"take\" Object=\"skiros:Product-9\" Gripper=\"rparts:GripperEffector-5\"/>";
  const auto r = run_checks(holding, task("sequence_star", {take}), "take_held", {}, &skills);
  const std::string message = r.only("unmet-pre-condition").message;
  CHECK(message.rfind("skill 'take': pre-condition ~Gripper.skiros:contain(Object) (line " +
                          std::to_string(ezs_test::kTakePreLine) + ")",
                      0) == 0);
  CHECK(message.substr(message.find(") does not hold")) ==
        ") does not hold in the scene (Gripper is rparts:GripperEffector-5, Object is skiros:Product-9), and no "
        "skill starts before it: the task fails as it starts");
  // After a place of the cup, which acts on both: clean.
  const auto placed =
      run_checks(holding, task("sequence_star", {place("skiros:Product-9"), take}), "take_placed", {}, &skills);
  CHECK(count(placed, "unmet-pre-condition") == 0);
}
