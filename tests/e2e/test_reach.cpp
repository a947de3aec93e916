// What `run` checks of the scene against the arm it drives (library/reach_checks.cpp): a pose farther from the
// arm's base than the arm reaches is an out-of-reach warning before anything moves.
#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "ezskiros/library/reach_checks.hpp"
#include "ezskiros/runtime/check_command.hpp"
#include "sessions.hpp"

using namespace ezs;
using ezs_e2e::task;

namespace {
namespace fs = std::filesystem;

/// The demo workcell with spot_b moved to x = 3 m, and its task's outcome and launch report.
struct FarRun {
  fs::path scene = fs::temp_directory_path() / ("ezs_reach_" + std::to_string(::getpid()) + ".turtle");
  std::string out, err;
  library::RunOutcome r;
  explicit FarRun(const std::string& from, const std::string& to) {
    std::ifstream in(std::string(EZS_DEMO_DIR) + "/workcell.turtle");
    std::ostringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    const auto at = s.find(from);
    REQUIRE(at != std::string::npos);
    s.replace(at, from.size(), to);
    std::ofstream(scene) << s;
    std::ostringstream o, e;
    r = library::run_session(task(scene.string(), std::string(EZS_DEMO_DIR) + "/pick_and_place.xml", 1), o, e);
    out = o.str();
    err = e.str();
  }
  ~FarRun() { fs::remove(scene); }
  FarRun(const FarRun&) = delete;
  FarRun& operator=(const FarRun&) = delete;
};

const std::string kSpotB =
    "skiros:PositionX \"0.45\"^^xsd:float ; skiros:PositionY \"-0.3\"^^xsd:float ; skiros:PositionZ \"0.0\"";

}  // namespace

TEST_CASE("run: the scene's poses past the arm's reach are warned about before anything moves") {
  const FarRun far(kSpotB,
                   "skiros:PositionX \"3.0\"^^xsd:float ; skiros:PositionY \"-0.3\"^^xsd:float ; "
                   "skiros:PositionZ \"0.0\"");
  std::string found;
  for (const auto& p : far.r.report.problems)
    if (p.code == "out-of-reach") {
      CHECK(p.severity == runtime::Severity::warning);
      CHECK(p.file == far.scene.string());
      found += std::to_string(p.line) + ": " + p.message + "\n";
    }
  // above_b and place_b (in element-id order) are given in spot_b's frame; the demo's arm reaches 1.53913 m.
  CHECK(found ==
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
  runtime::LaunchOptions o;
  o.scene = std::string(EZS_DEMO_DIR) + "/workcell.turtle";
  const runtime::LoadedLaunch l = runtime::load_launch(o, EZS_PROJECT_ONTOLOGY);
  std::ostringstream err;
  runtime::Report report;
  library::check_reach(*l.scene, o.scene, library::load_robot({}, err), report);
  CHECK(report.problems.empty());
  const std::string robots = std::string(EZS_SHARED_DIR) + "/../robots";
  library::RobotOptions ur5;
  ur5.urdf = robots + "/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf";
  ur5.package_paths = {robots};
  if (std::filesystem::exists(ur5.urdf)) {
    library::check_reach(*l.scene, o.scene, library::load_robot(ur5, err), report);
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
