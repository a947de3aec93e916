// What `run` checks of the scene against the arm it drives (library/reach_checks.cpp): a pose farther from the
// arm's base than the arm reaches is an out-of-reach warning before anything moves, one where the gripper is inside
// what is there a pose-in-collision warning (and one where the object a skill carries is), and an object that starts
// inside another an overlap warning.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../temp_file.hpp"
#include "ezskiros/library/compiled_ontology.hpp"
#include "ezskiros/library/reach_checks.hpp"
#include "ezskiros/library/registry.hpp"
#include "ezskiros/library/sim_environment.hpp"
#include "ezskiros/runtime/check_command.hpp"
#include "ezskiros/sim/tool_clearance.hpp"
#include "sessions.hpp"

using namespace ezs;
using ezs_e2e::task;

namespace {
namespace fs = std::filesystem;

/// The demo workcell with `from` replaced by `to`, written to `scene`.
void write_edited_workcell(const fs::path& scene, const std::string& from, const std::string& to) {
  std::ifstream in(std::string(EZS_DEMO_DIR) + "/workcell.turtle");
  std::ostringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  s.replace(at, from.size(), to);
  std::ofstream(scene) << s;
}

/// The demo workcell with `from` replaced by `to`, loaded (from `scene`, removed after).
runtime::LoadedLaunch load_edited_workcell(const fs::path& scene, const std::string& from, const std::string& to) {
  write_edited_workcell(scene, from, to);
  runtime::LaunchOptions o;
  o.scene = scene.string();
  runtime::LoadedLaunch l = runtime::load_launch(o, EZS_PROJECT_ONTOLOGY);
  fs::remove(scene);
  return l;
}

/// check_reach on the demo workcell with `from` replaced by `to`, for `robot` (the demo arm without one): what it
/// was given, and what it found.
struct EditedReach {
  runtime::LoadedLaunch launch;
  sim::SceneSpec objects;
  planner::ArmModel arm;
  runtime::Report report;
};
EditedReach check_reach_edited(const std::string& name, const std::string& from, const std::string& to,
                               const library::RobotOptions& robot = {}) {
  const fs::path scene = ezs_test::temp_path("reach_" + name + ".turtle");
  std::ostringstream err;
  EditedReach r{load_edited_workcell(scene, from, to), {}, library::load_robot(robot, err), {}};
  r.objects = library::scene_from_world(*r.launch.scene);
  library::check_arm_and_scene(*r.launch.scene, r.objects, scene.string(), r.arm, 1, r.report);
  return r;
}

const std::string kDemoTask = std::string(EZS_DEMO_DIR) + "/pick_and_place.xml";

/// A task (the demo's without `task_file`) on the demo workcell edited (spot_b moved to x = 3 m, a wider cup): its
/// outcome and launch report.
struct FarRun {
  fs::path scene = ezs_test::temp_path("reach.turtle");
  std::string out, err;
  library::RunOutcome r;
  explicit FarRun(const std::string& from, const std::string& to, const std::string& task_file = kDemoTask) {
    write_edited_workcell(scene, from, to);
    std::ostringstream o, e;
    r = library::run_session(task(scene.string(), task_file, 1), o, e);
    out = o.str();
    err = e.str();
  }
  ~FarRun() { fs::remove(scene); }
  FarRun(const FarRun&) = delete;
  FarRun& operator=(const FarRun&) = delete;
};

const std::string kSpotB =
    "skiros:PositionX \"0.45\"^^xsd:float ; skiros:PositionY \"-0.3\"^^xsd:float ; skiros:PositionZ \"0.0\"";

/// The demo task on the workcell with spot_b moved to x = `x` m.
FarRun spot_b_at(const std::string& x) {
  return FarRun(kSpotB, "skiros:PositionX \"" + x +
                            "\"^^xsd:float ; skiros:PositionY \"-0.3\"^^xsd:float ; skiros:PositionZ \"0.0\"");
}

/// The demo task on the workcell with a 50 x 30 x 5 cm board over spot_b, its centre `z` m up (added after the
/// file's last element).
FarRun board_over_spot_b(const std::string& z) {
  const std::string last = "skiros:PositionZ \"0.2\"^^xsd:float .";
  return FarRun(last,
                last +
                    "\nskiros:Obstacle-20 a skiros:Obstacle, owl:NamedIndividual ;\n    rdfs:label \"board\" ;\n"
                    "    skiros:Shape \"box\" ; skiros:SizeX \"0.5\"^^xsd:float ; skiros:SizeY \"0.3\"^^xsd:float ; "
                    "skiros:SizeZ \"0.05\"^^xsd:float ;\n    skiros:PositionX \"0.45\"^^xsd:float ; "
                    "skiros:PositionY \"-0.35\"^^xsd:float ; skiros:PositionZ \"" +
                    z + "\"^^xsd:float .\n");
}

/// The findings of one code, "LINE: MESSAGE" each.
std::string findings(const FarRun& run, const std::string& code) {
  std::string found;
  for (const auto& p : run.r.report.problems)
    if (p.code == code) {
      CHECK(p.severity == runtime::Severity::warning);
      CHECK(p.file == run.scene.string());
      found += std::to_string(p.line) + ": " + p.message + "\n";
    }
  return found;
}

}  // namespace

TEST_CASE("run: the scene's poses past the arm's reach are warned about before anything moves") {
  const FarRun far = spot_b_at("3.0");
  // above_b and place_b (in element-id order) are given in spot_b's frame; the demo's arm reaches 1.53913 m.
  CHECK(findings(far, "out-of-reach") ==
        "70: skiros:ApproachPose-11 (above_b) is 3.02531 m from the arm's base, and the arm reaches 1.53913 m: a "
        "motion to it cannot be planned\n"
        "66: skiros:PlacingPose-10 (place_b) is 3.01578 m from the arm's base, and the arm reaches 1.53913 m: a "
        "motion to it cannot be planned\n");
  CAPTURE(far.out);
  CHECK(far.r.report.problems.size() == 2);
  // A warning: the task runs, and fails where the warning said it would.
  CHECK(far.r.exit_code == 1);
  CHECK(far.out.find("cannot plan to skiros:ApproachPose-11: inverse kinematics: the target is out of reach") !=
        std::string::npos);
}

TEST_CASE("run: a board over spot_b high enough for the wrist, and the place runs under it") {
  // The board's underside 46 cm up: the goals are clear, and the launch says nothing. The approach turns the elbow
  // 3.5 rad from where the simulation started it: ODE's hinge angle read 2 pi off past pi, its motor turned the
  // elbow back, and the arm stopped against the board 32 cm from above_b (sim_world.cpp counts the turns now).
  const FarRun board = board_over_spot_b("0.485");
  CHECK(board.r.report.problems.empty());
  REQUIRE_MESSAGE(board.r.exit_code == 0, board.out);
  CHECK(ezs_e2e::miss(board.r, "Product-9", "TableSpot-7") < 0.02);
}

TEST_CASE("run: a pose nearer than the arm's reach that no joint values reach is out-of-reach too") {
  // spot_b 1.3 m out: nearer than the chain stretched (1.54 m, the bound the distance check has), farther than the
  // arm can put its tool pointing down. The launch said nothing; the pick ran, and the place failed.
  const FarRun far = spot_b_at("1.3");
  CHECK(findings(far, "out-of-reach") ==
        "70: skiros:ApproachPose-11 (above_b): the arm cannot put its tool centre point there (inverse kinematics: no "
        "joint configuration within the limits reaches the target (20 seeds tried)): a motion to it cannot be "
        "planned\n"
        "66: skiros:PlacingPose-10 (place_b): the arm cannot put its tool centre point there (inverse kinematics: no "
        "joint configuration within the limits reaches the target (20 seeds tried)): a motion to it cannot be "
        "planned\n");
  CHECK(far.r.report.problems.size() == 2);
  CHECK(far.r.exit_code == 1);
  CHECK(far.out.find("cannot plan to skiros:ApproachPose-11: inverse kinematics: no joint configuration within the "
                     "limits reaches the target") != std::string::npos);
}

TEST_CASE(
    "run: a board over spot_b that the wrist meets at above_b is a pose-in-collision warning, and the place "
    "fails there") {
  // The board's underside 42 cm up, over spot_b: the tool is clear of it at above_b (its centre point 25 cm up),
  // and every joint configuration that puts it there has the wrist in the board. The launch said nothing; the pick
  // ran, and the place failed to plan with the cup in the gripper.
  const FarRun board = board_over_spot_b("0.445");
  CHECK(findings(board, "pose-in-collision") ==
        "70: skiros:ApproachPose-11 (above_b): with the tool centre point there, the arm is in the scene's fixed parts "
        "at each of the 8 joint configurations the planner tries (the last: wrist_2_link touches skiros:Obstacle-20): "
        "a motion to it cannot be planned\n");
  CHECK(board.r.report.problems.size() == 1);
  // A warning: the task runs, and fails where it said.
  CHECK(board.r.exit_code == 1);
  CHECK(board.out.find("place@5/sequence_star#0/move_arm#1: cannot plan to skiros:ApproachPose-11: every "
                       "inverse-kinematics solution for the target is in collision (wrist_2_link touches "
                       "skiros:Obstacle-20)") != std::string::npos);
}

const std::string kPlaceB =
    "skiros:PositionX \"0.0\"^^xsd:float ; skiros:PositionY \"0.0\"^^xsd:float ; skiros:PositionZ \"0.07\"";

/// What the place's pose-in-collision says of place_b 4 cm low, with the cup in the gripper, for `who` (the skill
/// that carries it there, at its task line).
std::string cup_in_table(const std::string& who) {
  return "66: skiros:PlacingPose-10 (place_b): with the tool centre point there and skiros:Product-9 (cup) in the "
         "gripper, held as at skiros:GraspingPose-12 (" +
         who +
         " carries it there), the arm or what it holds is in the scene's fixed parts at each of the 8 joint "
         "configurations the planner tries (the last: skiros:Product-9 touches skiros:Workstation-1): a motion to it "
         "cannot be planned\n";
}

TEST_CASE(
    "run: a place pose that puts the held cup into the table is a pose-in-collision warning, and the place "
    "fails there") {
  // place_b 3 cm above spot_b, not 7: the gripper is clear of the table there, and the cup it holds 2 cm below the
  // tool centre point is 4 cm into it. The launch said nothing; the pick ran, and the place failed 7 s in.
  const FarRun low(kPlaceB,
                   "skiros:PositionX \"0.0\"^^xsd:float ; skiros:PositionY \"0.0\"^^xsd:float ; "
                   "skiros:PositionZ \"0.03\"");
  CHECK(findings(low, "pose-in-collision") == cup_in_table("skill 'place' at " + kDemoTask + ":5"));
  CHECK(low.r.report.problems.size() == 1);
  // A warning: the task runs, and fails where it said.
  CHECK(low.r.exit_code == 1);
  CHECK(low.out.find("place@5/sequence_star#0/move_arm#2: cannot plan to skiros:PlacingPose-10: every "
                     "inverse-kinematics solution for the target is in collision (skiros:Product-9 touches "
                     "skiros:Workstation-1)") != std::string::npos);
}

TEST_CASE("run: the held cup is judged where a compound's place carries it, and not where the empty gripper goes") {
  // pick_and_place: its place is a child, bound by its remap of Target. place_b 5 cm up: the cup in the gripper is
  // 2 cm into the table; the pick's poses (the cup not yet held) and above_b (the cup 21 cm up) are clear.
  const ezs_test::TempFile task("pick_and_place_task.xml",
                                "<task name=\"t\">\n  <skill type=\"pick_and_place\" Object=\"skiros:Product-9\" "
                                "Gripper=\"rparts:GripperEffector-5\" Target=\"skiros:TableSpot-7\"/>\n</task>\n");
  const FarRun low(kPlaceB,
                   "skiros:PositionX \"0.0\"^^xsd:float ; skiros:PositionY \"0.0\"^^xsd:float ; "
                   "skiros:PositionZ \"0.05\"",
                   task.path);
  const std::string found = findings(low, "pose-in-collision");
  const std::string who = "skill 'pick_and_place', its child 'place' (line ";
  const auto line = found.find(who);
  REQUIRE_MESSAGE(line != std::string::npos, found);
  const std::string child_line = found.substr(line + who.size(), found.find(')', line) - line - who.size());
  CHECK(child_line.find_first_not_of("0123456789") == std::string::npos);  // child<Place>'s line in pick_place.hpp
  CHECK(found == cup_in_table(who + child_line + ") at " + task.path + ":2"));
  CHECK(low.r.report.problems.size() == 1);
  CHECK(low.r.exit_code == 1);
  CHECK(low.out.find("cannot plan to skiros:PlacingPose-10: every inverse-kinematics solution for the target is in "
                     "collision (skiros:Product-9 touches skiros:Workstation-1)") != std::string::npos);
}

TEST_CASE("run: a pose that moves with an object is not judged where the scene has it") {
  // The cup 3 m away: its grasp and approach poses, in its frame, move with it; the pick fails at run time.
  const FarRun cup(
      "skiros:PositionX \"0.45\"^^xsd:float ; skiros:PositionY \"0.3\"^^xsd:float ; "
      "skiros:PositionZ \"0.05\"",
      "skiros:PositionX \"3.0\"^^xsd:float ; skiros:PositionY \"0.3\"^^xsd:float ; "
      "skiros:PositionZ \"0.05\"");
  for (const auto& p : cup.r.report.problems) CHECK(p.code != "out-of-reach");
  CHECK(cup.r.exit_code == 1);
  CHECK(cup.out.find("inverse kinematics: the target is out of reach") != std::string::npos);
}

TEST_CASE("the demo workcell's poses are all within the demo arm's reach, and the real UR5's") {
  // With the demo task: what its place carries the cup to is judged too (check_carried_objects).
  runtime::LaunchOptions o;
  o.scene = std::string(EZS_DEMO_DIR) + "/workcell.turtle";
  o.task = kDemoTask;
  const runtime::LoadedLaunch l = runtime::load_launch(o, EZS_PROJECT_ONTOLOGY);
  const runtime::SkillRegistry skills = library::registry();
  runtime::CheckedLaunch checked = runtime::check_loaded(l, skills, library::compiled_ontology(), l.config);
  REQUIRE(checked.report.problems.empty());
  REQUIRE(checked.started.skills.size() == 7);  // pick and place, and their children on values of their own
  std::ostringstream err;
  runtime::Report report;
  library::check_arm_and_scene(*l.scene, library::scene_from_world(*l.scene), o.scene, library::load_robot({}, err), 1,
                               report, &checked);
  CHECK(report.problems.empty());
  // Past the skills the launch keeps, a note says what is not judged.
  checked.started.cut = true;
  runtime::Report cut;
  library::check_arm_and_scene(*l.scene, library::scene_from_world(*l.scene), o.scene, library::load_robot({}, err), 1,
                               cut, &checked);
  CHECK(cut.notes ==
        std::vector<std::string>{kDemoTask + ": the task starts more than 10000 skills on different values: what "
                                             "those past them carry is not judged (the limit is 10000 "
                                             "(docs/hardening.md, \"Limits\"))"});
  checked.started.cut = false;
  const std::string robots = std::string(EZS_SHARED_DIR) + "/../robots";
  library::RobotOptions ur5;
  ur5.urdf = robots + "/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf";
  ur5.package_paths = {robots};
  if (std::filesystem::exists(ur5.urdf)) {
    library::check_arm_and_scene(*l.scene, library::scene_from_world(*l.scene), o.scene, library::load_robot(ur5, err),
                                 1, report, &checked);
    CHECK(report.problems.empty());
  } else {
    MESSAGE("../shared/robots is absent: the UR5 is skipped");
  }
}

TEST_CASE("run: a pose whose position is not a number is the scene check's, not out of reach") {
  const FarRun nan(
      "rdfs:label \"above_b\" ; skiros:BaseFrameId \"skiros:TableSpot-7\"^^xsd:string ;\n"
      "    skiros:PositionX \"0.0\"",
      "rdfs:label \"above_b\" ; skiros:BaseFrameId \"skiros:TableSpot-7\"^^xsd:string ;\n"
      "    skiros:PositionX \"NaN\"");
  std::string codes;
  for (const auto& p : nan.r.report.problems) codes += p.code + " ";
  CHECK(codes == "non-finite-number ");
}

TEST_CASE("run: a cup wider than the gripper opens is a pose-in-collision warning at its grasp pose") {
  const FarRun wide("skiros:SizeX \"0.06\"^^xsd:float ; skiros:SizeY \"0.06\"",
                    "skiros:SizeX \"0.2\"^^xsd:float ; skiros:SizeY \"0.2\"");
  CHECK(findings(wide, "pose-in-collision") ==
        "74: skiros:GraspingPose-12 (grasp_cup): with the tool centre point there, finger_left touches "
        "skiros:Product-9 whether the fingers are open or closed: a motion to it cannot be planned\n");
  CHECK(wide.r.report.problems.size() == 1);
  // The approach 20 cm above it is clear; the pick fails where the warning said, at the grasp.
  CHECK(wide.r.exit_code == 1);
  CHECK(wide.out.find("move_arm#3: cannot plan to skiros:GraspingPose-12: every inverse-kinematics solution for "
                      "the target is in collision") != std::string::npos);
}

TEST_CASE("run: a place spot inside the wall is a pose-in-collision warning at each of its poses") {
  const FarRun in_wall(kSpotB,
                       "skiros:PositionX \"0.45\"^^xsd:float ; skiros:PositionY \"0.0\"^^xsd:float ; "
                       "skiros:PositionZ \"0.0\"");
  // In element-id order, as out-of-reach.
  CHECK(findings(in_wall, "pose-in-collision") ==
        "70: skiros:ApproachPose-11 (above_b): with the tool centre point there, wrist_3_link touches "
        "skiros:Obstacle-8 whether the fingers are open or closed: a motion to it cannot be planned\n"
        "66: skiros:PlacingPose-10 (place_b): with the tool centre point there, tool0 touches skiros:Obstacle-8 "
        "whether the fingers are open or closed: a motion to it cannot be planned\n");
  CHECK(in_wall.r.report.problems.size() == 2);
  CHECK(in_wall.r.exit_code == 1);
  CHECK(in_wall.out.find("place@5/sequence_star#0/move_arm#1: cannot plan to skiros:ApproachPose-11: every "
                         "inverse-kinematics solution for the target is in collision") != std::string::npos);
}

TEST_CASE("run: a place spot where the cup stands at launch is not in collision: the cup is picked first") {
  // spot_b on spot_a: place_b is inside the cup, which the task picks before it places. Objects a skill can move
  // are not what a pose fixed in the world is judged against.
  const FarRun on_the_cup(kSpotB,
                          "skiros:PositionX \"0.45\"^^xsd:float ; skiros:PositionY \"0.3\"^^xsd:float ; "
                          "skiros:PositionZ \"0.0\"");
  CHECK(findings(on_the_cup, "pose-in-collision").empty());
  CHECK(on_the_cup.r.report.problems.empty());
}

TEST_CASE("run: a contact with the fingers open only is a warning for a motion with the gripper open") {
  // The wall moved beside place_b and above_b: the open fingers (their outer faces 5.5 cm off the tool's axis)
  // reach 2 mm into it; the palm (5 cm) and the closed fingers do not. The place comes to place_b holding the cup,
  // opens, and the retreat to above_b, open, cannot be planned.
  const FarRun beside(
      "skiros:PositionX \"0.45\"^^xsd:float ; skiros:PositionY \"0.0\"^^xsd:float ; "
      "skiros:PositionZ \"0.175\"",
      "skiros:PositionX \"0.553\"^^xsd:float ; skiros:PositionY \"-0.3\"^^xsd:float ; "
      "skiros:PositionZ \"0.175\"");
  const std::string open_only =
      ": with the tool centre point there, finger_left touches skiros:Obstacle-8 with the fingers open (closed, "
      "they clear it): a motion to it with the gripper open cannot be planned\n";
  CHECK(findings(beside, "pose-in-collision") ==
        "70: skiros:ApproachPose-11 (above_b)" + open_only + "66: skiros:PlacingPose-10 (place_b)" + open_only);
  CHECK(beside.r.report.problems.size() == 2);
  CHECK(beside.r.exit_code == 1);
  CHECK(beside.out.find("place@5/sequence_star#0/move_arm#4: cannot plan to skiros:ApproachPose-11: every "
                        "inverse-kinematics solution for the target is in collision (finger_left touches "
                        "skiros:Obstacle-8)") != std::string::npos);
}

namespace {
const std::string kCup =
    "skiros:PositionX \"0.45\"^^xsd:float ; skiros:PositionY \"0.3\"^^xsd:float ; skiros:PositionZ \"0.05\"";
}  // namespace

TEST_CASE("run: a cup sunk into the table is an overlap warning, and the pick fails where it said") {
  const FarRun sunk(kCup,
                    "skiros:PositionX \"0.45\"^^xsd:float ; skiros:PositionY \"0.3\"^^xsd:float ; "
                    "skiros:PositionZ \"0.0\"");
  CHECK(findings(sunk, "overlap") ==
        "59: skiros:Product-9 (cup) is 0.05 m into skiros:Workstation-1 (table) as the scene places them: the "
        "simulation pushes it out as it starts\n");
  CHECK(sunk.r.report.problems.size() == 1);
  CHECK(sunk.r.exit_code == 1);
  CHECK(sunk.out.find("gripper_close#4: the gripper closed without holding skiros:Product-9") != std::string::npos);
}

TEST_CASE("run: a cup standing inside the wall is an overlap warning by its centre") {
  const FarRun in_wall(kCup,
                       "skiros:PositionX \"0.45\"^^xsd:float ; skiros:PositionY \"0.0\"^^xsd:float ; "
                       "skiros:PositionZ \"0.05\"");
  CHECK(findings(in_wall, "overlap") ==
        "59: skiros:Product-9 (cup) has its centre inside skiros:Obstacle-8 (wall) as the scene places them: the "
        "simulation starts with one inside the other\n");
  // Its grasp and approach poses move with it, and are judged against it alone: the wall is the planner's.
  CHECK(in_wall.r.report.problems.size() == 1);
  CHECK(in_wall.r.exit_code == 1);
}

TEST_CASE("check_overlaps: 100 overlaps listed, and a note counts the rest") {
  const fs::path scene = ezs_test::temp_path("overlaps.turtle");
  {
    std::ofstream out(scene);
    out << "@prefix skiros: <http://rvmi.aau.dk/ontologies/skiros.owl#> .\n"
           "@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .\n"
           "skiros:Workstation-1 a skiros:Workstation ; skiros:Shape \"box\" ; skiros:SizeX \"20.0\"^^xsd:float ; "
           "skiros:SizeY \"20.0\"^^xsd:float ; skiros:SizeZ \"0.05\"^^xsd:float ; skiros:PositionX "
           "\"5.0\"^^xsd:float ; skiros:PositionY \"5.0\"^^xsd:float ; skiros:PositionZ \"-0.025\"^^xsd:float .\n";
    for (int i = 0; i < 103; ++i)  // each cup 3 cm into the table, on a line of its own
      out << "skiros:Product-" << 10 + i << " a skiros:Product ; skiros:Shape \"cylinder\" ; skiros:SizeX "
          << "\"0.06\"^^xsd:float ; skiros:SizeY \"0.06\"^^xsd:float ; skiros:SizeZ \"0.1\"^^xsd:float ; "
          << "skiros:PositionX \"" << 0.1 * (i % 50) << "\"^^xsd:float ; skiros:PositionY \"" << 0.2 * (i / 50)
          << "\"^^xsd:float ; skiros:PositionZ \"0.02\"^^xsd:float .\n";
  }
  runtime::LaunchOptions o;
  o.scene = scene.string();
  const runtime::LoadedLaunch l = runtime::load_launch(o, EZS_PROJECT_ONTOLOGY);
  fs::remove(scene);
  runtime::Report report;
  library::check_overlaps(*l.scene, library::scene_from_world(*l.scene), o.scene, report);
  REQUIRE(report.problems.size() == library::kOverlapsReported);
  CHECK(report.problems.front().line == 4);
  CHECK(report.problems.front().message ==
        "skiros:Product-10 is 0.03 m into skiros:Workstation-1 as the scene places them: the simulation pushes it out "
        "as it starts");
  REQUIRE(report.notes.size() == 1);
  CHECK(report.notes.front() == o.scene + ": 3 more overlaps of the scene's shapes are not listed");
}

TEST_CASE("check_overlaps: a cup so large it holds the wall's centre and the table's") {
  const fs::path scene = ezs_test::temp_path("overlaps_big.turtle");
  const runtime::LoadedLaunch l = load_edited_workcell(
      scene, "skiros:SizeX \"0.06\"^^xsd:float ; skiros:SizeY \"0.06\"^^xsd:float ; skiros:SizeZ \"0.1\"",
      "skiros:SizeX \"1.0\"^^xsd:float ; skiros:SizeY \"1.0\"^^xsd:float ; skiros:SizeZ \"0.5\"");
  runtime::Report report;
  library::check_overlaps(*l.scene, library::scene_from_world(*l.scene), scene.string(), report);
  std::string found;
  for (const auto& p : report.problems) found += std::to_string(p.line) + ": " + p.message + "\n";
  CHECK(found ==
        "59: skiros:Product-9 (cup) holds the centre of skiros:Obstacle-8 (wall) as the scene places them: the "
        "simulation starts with one inside the other\n"
        "59: skiros:Product-9 (cup) holds the centre of skiros:Workstation-1 (table) as the scene places them: the "
        "simulation starts with one inside the other\n");
}

TEST_CASE("check_reach: the real UR5, ezskiros's gripper mounted on it, finds the wide cup's grasp pose too") {
  const std::string robots = std::string(EZS_SHARED_DIR) + "/../robots";
  library::RobotOptions ur5;
  ur5.urdf = robots + "/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf";
  ur5.package_paths = {robots};
  if (!fs::exists(ur5.urdf)) {
    MESSAGE("../shared/robots is absent: the UR5 is skipped");
    return;
  }
  const runtime::Report report = check_reach_edited("ur5", "skiros:SizeX \"0.06\"^^xsd:float ; skiros:SizeY \"0.06\"",
                                                    "skiros:SizeX \"0.2\"^^xsd:float ; skiros:SizeY \"0.2\"", ur5)
                                     .report;
  REQUIRE(report.problems.size() == 1);
  CHECK(report.problems[0].line == 74);
  CHECK(report.problems[0].message ==
        "skiros:GraspingPose-12 (grasp_cup): with the tool centre point there, ezs_finger_left touches "
        "skiros:Product-9 whether the fingers are open or closed: a motion to it cannot be planned");
}

TEST_CASE("check_reach: a contact with the fingers closed only is a grasp, and no warning") {
  // The cup as a box: the closed fingers at its grasp pose are inside it (1 cm apart, the box 6 cm wide), the open
  // ones clear it. (As a cylinder, ODE's cylinder-box test sees no contact for a finger whose centre is inside.)
  const EditedReach r = check_reach_edited("box", "rdfs:label \"cup\" ;\n    skiros:Shape \"cylinder\"",
                                           "rdfs:label \"cup\" ;\n    skiros:Shape \"box\"");
  CHECK(r.report.problems.empty());
  // What check_reach saw at the grasp pose: the cup, closed only.
  const sim::ToolClearance tool(r.arm, r.objects);
  const auto cup = [&](std::size_t i) { return r.objects.objects[i].label == "skiros:Product-9"; };
  const Eigen::Isometry3d grasp =
      library::element_pose(*r.launch.scene, "http://rvmi.aau.dk/ontologies/skiros.owl#GraspingPose-12");
  CHECK(tool.touches(grasp, r.arm.finger_travel(), cup).empty());
  CHECK(tool.touches(grasp, 0, cup) == "finger_left touches skiros:Product-9");
}

TEST_CASE("check_reach: one finger's contact open and the other's closed are both named") {
  // The wall made a block 8 cm wide at finger height beside place_b (x 0.38 to 0.46, the spot at 0.45): open, the
  // right finger (x 0.395 to 0.405) is inside it and the left one (0.495 to 0.505) clears it; closed, the left
  // one (0.455 to 0.465) reaches 5 mm into it. The palm, 1 cm above the block's top, touches nothing.
  const runtime::Report report =
      check_reach_edited(
          "both",
          "skiros:SizeX \"0.1\"^^xsd:float ; skiros:SizeY \"0.05\"^^xsd:float ; skiros:SizeZ \"0.35\"^^xsd:float ;\n"
          "    skiros:PositionX \"0.45\"^^xsd:float ; skiros:PositionY \"0.0\"^^xsd:float ; skiros:PositionZ \"0.175\"",
          "skiros:SizeX \"0.08\"^^xsd:float ; skiros:SizeY \"0.05\"^^xsd:float ; skiros:SizeZ \"0.03\"^^xsd:float ;\n"
          "    skiros:PositionX \"0.42\"^^xsd:float ; skiros:PositionY \"-0.3\"^^xsd:float ; skiros:PositionZ \"0.08\"")
          .report;
  REQUIRE(report.problems.size() == 1);
  CHECK(report.problems[0].line == 66);
  CHECK(report.problems[0].message ==
        "skiros:PlacingPose-10 (place_b): with the tool centre point there, finger_right touches skiros:Obstacle-8 "
        "with the fingers open, and finger_left touches skiros:Obstacle-8 closed: a motion to it cannot be planned");
}

TEST_CASE("run: a cup at a position that is not a number is the scene check's error, and ODE never sees it") {
  // The overlap search once handed it to ODE's hash space, which aborted the process on its bounds.
  const FarRun nan(kCup,
                   "skiros:PositionX \"NaN\"^^xsd:float ; skiros:PositionY \"0.3\"^^xsd:float ; "
                   "skiros:PositionZ \"0.05\"");
  std::string codes;
  for (const auto& p : nan.r.report.problems) codes += p.code + " ";
  CHECK(codes == "non-finite-number ");
  CHECK(nan.r.exit_code == 1);
  CHECK_FALSE(nan.r.simulated);
}
