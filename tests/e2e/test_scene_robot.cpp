// The scene's robot element names its URDF (skiros:RobotDescription, skiros:TipLink): a path relative to the scene
// file; the command line's --robot wins; a file that is not there is an error at the value's line.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../test_support.hpp"
#include "sessions.hpp"

using namespace ezs;
using ezs_e2e::miss;
using ezs_e2e::task;

namespace {
namespace fs = std::filesystem;

/// The demo workcell with `extra` Turtle appended, in a directory of its own with the 7-joint arm in arm/.
struct SceneDir {
  fs::path dir;
  std::string scene;
  explicit SceneDir(const std::string& name, const std::string& extra)
      : dir(fs::temp_directory_path() / ("ezs_scene_robot_" + name)) {
    fs::remove_all(dir);
    fs::create_directories(dir / "arm");
    fs::copy_file(EZS_ARM7_URDF, dir / "arm" / "ezs_arm7.urdf");
    std::ifstream in(std::string(EZS_DEMO_DIR) + "/workcell.turtle");
    std::ostringstream text;
    text << in.rdbuf() << extra;
    scene = (dir / "workcell.turtle").string();
    std::ofstream(scene) << text.str();
  }
  ~SceneDir() { fs::remove_all(dir); }
  SceneDir(const SceneDir&) = delete;
  SceneDir& operator=(const SceneDir&) = delete;
  /// The line of the scene the appended Turtle starts on.
  [[nodiscard]] int extra_line() const {
    std::ifstream in(std::string(EZS_DEMO_DIR) + "/workcell.turtle");
    int lines = 0;
    for (std::string l; std::getline(in, l);) ++lines;
    return lines + 1;
  }
};

library::RunOptions demo_in(const SceneDir& d) {
  return task(d.scene, std::string(EZS_DEMO_DIR) + "/pick_and_place.xml", 1);
}
}  // namespace

TEST_CASE("the scene's robot names its URDF relative to the scene file: the demo runs on that arm") {
  const SceneDir d("relative", "cora:Robot-2 skiros:RobotDescription \"arm/ezs_arm7.urdf\" .\n");
  std::ostringstream out, err;
  const auto r = library::run_session(demo_in(d), out, err);
  REQUIRE_MESSAGE(r.exit_code == 0, (out.str() + err.str()));
  CHECK(r.environment->arm().dof() == 7);
  CHECK(r.environment->arm().source() == (d.dir / "arm" / "ezs_arm7.urdf").string());
  CHECK(miss(r, "Product-9", "TableSpot-7") < 0.02);
}

TEST_CASE("the command line's --robot wins over the scene's robot description") {
  const SceneDir d("given", "cora:Robot-2 skiros:RobotDescription \"arm/ezs_arm7.urdf\" .\n");
  library::RunOptions o = demo_in(d);
  o.robot.urdf = library::demo_arm_urdf();
  std::ostringstream out, err;
  const auto r = library::run_session(o, out, err);
  REQUIRE_MESSAGE(r.exit_code == 0, (out.str() + err.str()));
  CHECK(r.environment->arm().dof() == 6);
}

TEST_CASE("a robot description that is not there: an input error at the scene's line, nothing runs") {
  const SceneDir d("missing", "rparts:ArmDevice-3 skiros:RobotDescription \"arm/none\\n.urdf\" .\n");
  std::ostringstream out, err;
  const auto r = library::run_session(demo_in(d), out, err);
  CHECK(r.exit_code == 2);
  CHECK(r.environment == nullptr);
  CHECK(err.str() == "error: " + d.scene + ":" + std::to_string(d.extra_line()) +
                         ": rparts:ArmDevice-3's skiros:RobotDescription \"arm/none\\x0a.urdf\": no such file (a path "
                         "relative to the scene file, file:// or package:// on the package path: --package-path DIR, "
                         "ROS_PACKAGE_PATH)\n");
}

TEST_CASE("the scene's skiros:TipLink names the tool centre point of the URDF it names") {
  const SceneDir d("tip", "cora:Robot-2 skiros:RobotDescription \"arm/ezs_arm7.urdf\" ; skiros:TipLink \"flange\" .\n");
  std::ostringstream out, err;
  const auto r = library::run_session(demo_in(d), out, err);
  CHECK(r.exit_code == 2);
  CHECK(err.str() ==
        (d.dir / "arm" / "ezs_arm7.urdf").string() + ": error: no link 'flange' (the tool centre point)\n");
}

TEST_CASE("names from the files and the command line reach the terminal on one line each: a line break is shown") {
  // A task named with a line break, run with progress: no line of the output is one the name began.
  const SceneDir d("one_line", "");
  std::ifstream in(std::string(EZS_DEMO_DIR) + "/pick_and_place.xml");
  std::ostringstream text;
  text << in.rdbuf();
  std::string task_text = text.str();
  const std::string named = "<task name=\"demo\">";
  task_text.replace(task_text.find(named), named.size(), "<task name=\"demo&#10;error: fake\">");
  const std::string task_file = (d.dir / "task.xml").string();
  std::ofstream(task_file) << task_text;
  library::RunOptions o = task(d.scene, task_file, 1);
  o.quiet = false;
  std::ostringstream out, err;
  const auto r = library::run_session(o, out, err);
  REQUIRE_MESSAGE(r.exit_code == 0, (out.str() + err.str()));
  CHECK(out.str().find("] demo<U+000A>error: fake/sequence_star@3: success\n") != std::string::npos);
  CHECK(out.str().find("\ntask 'demo<U+000A>error: fake' succeeded after ") != std::string::npos);
  CHECK(out.str().find("\nerror: fake") == std::string::npos);
  // A tool centre point named with a line break: the error that names it is one line.
  library::RunOptions tip = demo_in(d);
  tip.robot.tip = "none\nerror: fake";
  std::ostringstream tip_out, tip_err;
  CHECK(library::run_session(tip, tip_out, tip_err).exit_code != 0);
  CHECK(tip_err.str() ==
        library::demo_arm_urdf() + ": error: no link 'none<U+000A>error: fake' (the tool centre point)\n");
}
