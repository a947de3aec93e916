// `ezskiros check` through the command layer: exit codes, the text report grouped by file, the JSON report.
#include <doctest/doctest.h>

#include <algorithm>
#include <sstream>

#include "../command_runner.hpp"
#include "../runtime/launch_fixture.hpp"
#include "ezskiros/app/launch_commands.hpp"

namespace {
using Run = ezs_test::CommandRun;
Run check(const std::vector<std::string>& args) {
  static const ezs::runtime::SkillRegistry skills = ezs::library::registry();
  return ezs_test::run_command(ezs::app::check_command(skills), args);
}
const std::string kScene = std::string(EZS_DEMO_DIR) + "/workcell.turtle";
const std::string kTask = std::string(EZS_DEMO_DIR) + "/pick_and_place.xml";

/// `--ontology` with the six real SkiROS2 files and the project's ontology as an overlay, after `args`.
std::vector<std::string> with_real_skiros2(std::vector<std::string> args) {
  args.push_back("--ontology");
  for (const char* f : {"owl/skiros.owl", "owl/skirosExtra.owl", "owl/IEEE-1872-2015/RParts.owl",
                        "owl/IEEE-1872-2015/cora.owl", "owl/IEEE-1872-2015/coraX.owl", "owl/IEEE-1872-2015/sumo.owl"})
    args.push_back(ezs_test::shared(f));
  args.push_back(EZS_PROJECT_ONTOLOGY);
  return args;
}
}  // namespace

TEST_CASE("exit 0 when clean") {
  const Run r = check({"--scene", kScene, "--task", kTask});
  CHECK(r.code == 0);
  CHECK(r.out == "0 error(s), 0 warning(s)\n");
}

TEST_CASE("exit 1 when problems are found, JSON is stable") {
  ezs_test::TempDir dir("check_json");
  dir.write("t.xml", ezs_test::replaced(ezs_test::demo_task(), "type=\"place\"", "type=\"plcae\""));
  const Run r = check({"--scene", kScene, "--task", dir.file("t.xml"), "--format", "json"});
  CHECK(r.code == 1);
  CHECK(r.out ==
        "{\n  \"errors\": 1,\n  \"warnings\": 0,\n  \"problems\": [\n    {\n      \"severity\": \"error\",\n"
        "      \"code\": \"unknown-skill\",\n      \"file\": \"" +
            dir.file("t.xml") +
            "\",\n      \"line\": 5,\n"
            "      \"message\": \"unknown skill 'plcae' (did you mean 'place'?)\"\n    }\n  ],\n  \"notes\": []\n}\n");
}

TEST_CASE("exit 2 for unusable input: truncated, binary, unknown prefixes, missing files") {
  ezs_test::TempDir dir("check_bad");
  const std::string scene = ezs_test::demo_scene();
  dir.write("truncated.turtle", scene.substr(0, scene.size() / 2));
  dir.write("binary.turtle", std::string("\x7f"
                                         "ELF\x02\x01\x01\x00\x00",
                                         9));
  dir.write("prefix.turtle", "skiros:A a skiros:B .\n");
  for (const char* f : {"truncated.turtle", "binary.turtle", "prefix.turtle"}) {
    CAPTURE(f);
    const Run r = check({"--scene", dir.file(f), "--task", kTask});
    CHECK(r.code == 2);
    CHECK(r.err.rfind(dir.file(f) + ":", 0) == 0);
  }
  CHECK(check({"--scene", "/nonexistent.turtle", "--task", kTask}).code == 2);
  CHECK(check({"--scene", kScene, "--task", "/nonexistent.xml"}).code == 2);
  // A missing required option is a usage error (docs/commands.md#exit-codes), not unusable input.
  const Run usage = check({"--task", kTask});
  CHECK(usage.code == ezs::app::exit_code::usage);
  CHECK(usage.err == "ezskiros check: --scene is required\nRun 'ezskiros check --help' for its options.\n");
}

TEST_CASE("the real SkiROS2 files with ontologies/ezskiros.ttl as an overlay: no drift for any compiled skill") {
  ezs_test::require_shared();
  const Run r = check(with_real_skiros2({"--scene", kScene, "--task", kTask}));
  CHECK(r.code == 0);
  // The real set declares far more than the skills use; that difference is a warning, and the only one.
  CHECK(r.out.find("0 error(s), 1 warning(s)") != std::string::npos);
  CHECK(r.out.find("differs from the compiled one") != std::string::npos);
  CHECK(r.out.find("in entities no compiled skill uses [ontology-drift]") != std::string::npos);
}

TEST_CASE("what reading the files warns about is in the report, at its line") {
  ezs_test::TempDir dir("check_load_warnings");
  const std::string scene = ezs_test::slurp(kScene);
  dir.write("s.turtle", scene + "\nskiros:Product a owl:class .\nskiros:Part a owl:class .\n");
  const Run r = check({"--scene", dir.file("s.turtle"), "--task", kTask});
  const int line = 1 + static_cast<int>(std::count(scene.begin(), scene.end(), '\n')) + 1;
  CHECK(r.code == 0);
  CHECK(r.out ==
        dir.file("s.turtle") + "\n  " + dir.file("s.turtle") + ":" + std::to_string(line) +
            ": warning: 'owl:class' (lower case) is not OWL; read as owl:Class here and in the rest of this "
            "file (SkiROS2 writes it when it saves a scene); write owl:Class [ontology-warning]\n0 error(s), 1 "
            "warning(s)\n");
}

TEST_CASE("SkiROS2's own scenes break none of the overlay's typing axioms") {
  // What remains are classes and properties of ontologies these scenes come with but ../shared does not
  // hold (pyrobosim's rooms and doors, SkiROS2's skill-description classes): docs/launch-checks.md.
  ezs_test::require_shared();
  for (const char* scene : {"scenes/examples_planning_scene.turtle", "scenes/pyrobosim_p1_scene.turtle",
                            "scenes/skill_learning_simulation.turtle"}) {
    CAPTURE(scene);
    const Run r = check(with_real_skiros2({"--scene", ezs_test::shared(scene)}));
    std::istringstream lines(r.out);
    for (std::string line; std::getline(lines, line);) {
      if (line.find(": error: ") == std::string::npos) continue;
      CAPTURE(line);
      const bool unknown = line.ends_with("[unknown-class]") || line.ends_with("[unknown-property]");
      CHECK(unknown);
    }
  }
}
