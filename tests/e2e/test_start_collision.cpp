// run's start-in-collision check: an arm that starts touching itself or the scene cannot move, and the task failed
// at its first motion ("the start configuration is in collision"), after the launch had accepted it. A robot's
// links that touch by design are allowed by its SRDF (--srdf), and then the task runs.
#include <doctest/doctest.h>
#include <fstream>
#include <sstream>
#include <string>

#include "edited_arm.hpp"
#include "sessions.hpp"

using ezs_e2e::task;

namespace {

const std::string kWorkcell = std::string(EZS_DEMO_DIR) + "/workcell.turtle";
const std::string kTask = std::string(EZS_DEMO_DIR) + "/pick_and_place.xml";

struct Run {
  std::string out, err;
  ezs::library::RunOutcome r;
  explicit Run(ezs::library::RunOptions o) {
    std::ostringstream a, b;
    r = ezs::library::run_session(o, a, b);
    out = a.str();
    err = b.str();
  }
};

}  // namespace

TEST_CASE("run: a cable guide touching the wrist is refused at launch, and the SRDF's pair lets the task run") {
  const ezs_test::EditedArm guide(
      "start_cable_guide", [](std::string& urdf) { ezs_test::add_before_tcp_joint(urdf, ezs_test::kCableGuide); });
  ezs::library::RunOptions o = task(kWorkcell, kTask, 1);
  o.robot.urdf = guide.path;
  const Run refused(o);
  CHECK(refused.r.exit_code == 1);
  CHECK_FALSE(refused.r.simulated);
  CHECK(refused.out.find(kWorkcell +
                         ":26: error: rparts:ArmDevice-3 (arm) at its start configuration, the fingers open: "
                         "cable_guide touches wrist_2_link, and no motion can be planned from there; if the two links "
                         "touch by design, the robot's SRDF (--srdf) allows the pair: <disable_collisions "
                         "link1=\"cable_guide\" link2=\"wrist_2_link\"/> [start-in-collision]\n") != std::string::npos);
  CHECK(refused.out.find("ezskiros run: refused: problems found at launch; nothing moved") != std::string::npos);

  // The rule the message writes, in an SRDF as MoveIt's setup assistant writes one.
  const ezs_test::TempFile srdf(
      "guide.srdf",
      "<?xml version=\"1.0\"?>\n<robot name=\"ezs_ur5\">\n  <group name=\"manipulator\">\n    <chain "
      "base_link=\"base_link\" tip_link=\"tcp\"/>\n  </group>\n  <disable_collisions "
      "link1=\"cable_guide\" link2=\"wrist_2_link\" reason=\"Always\"/>\n</robot>\n");
  o.robot.srdf = srdf.path;
  const Run ran(o);
  REQUIRE_MESSAGE(ran.r.exit_code == 0, (ran.out + ran.err));
  CHECK(ran.err.empty());
  CHECK(ezs_e2e::miss(ran.r, "Product-9", "TableSpot-7") < 0.02);
}

TEST_CASE("run: an SRDF naming a link the robot lacks is the SRDF's error at its line, and nothing runs") {
  const ezs_test::TempFile srdf("typo.srdf",
                                "<?xml version=\"1.0\"?>\n<robot name=\"ezs_ur5\">\n  <disable_collisions "
                                "link1=\"cable_guide\" link2=\"wrist_2_link\"/>\n</robot>\n");
  ezs::library::RunOptions o = task(kWorkcell, kTask, 1);
  o.robot.srdf = srdf.path;
  const Run r(o);
  CHECK(r.r.exit_code == 2);
  CHECK_FALSE(r.r.simulated);
  CHECK(r.err == srdf.path + ":3: error: no link 'cable_guide' in " + ezs::library::demo_arm_urdf() +
                     " (an SRDF's collision rules name the URDF's links)\n");
}

TEST_CASE("run: an arm that starts inside the wall is refused at launch, naming what it touches") {
  std::ifstream in(kWorkcell);
  std::ostringstream text;
  text << in.rdbuf();
  std::string scene = text.str();
  // The wall moved to the arm's home pose (0.3, 0, 0.5), where the tool centre point starts.
  const std::string wall = R"(skiros:PositionX "0.45"^^xsd:float ; skiros:PositionY "0.0"^^xsd:float ; )"
                           R"(skiros:PositionZ "0.175"^^xsd:float)";
  const auto at = scene.find(wall);
  REQUIRE(at != std::string::npos);
  scene.replace(at, wall.size(),
                R"(skiros:PositionX "0.3"^^xsd:float ; skiros:PositionY "0.0"^^xsd:float ; )"
                R"(skiros:PositionZ "0.5"^^xsd:float)");
  const ezs_test::TempFile edited("wall.turtle", scene);
  const Run r(task(edited.path, kTask, 1));
  CHECK(r.r.exit_code == 1);
  CHECK_FALSE(r.r.simulated);
  CHECK(r.out.find(edited.path + ":26: error: rparts:ArmDevice-3 (arm) at its start configuration, the fingers open: "
                                 "skiros:Obstacle-8 touches finger_right, and no motion can be planned from there "
                                 "[start-in-collision]\n") != std::string::npos);
}
