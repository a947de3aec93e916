// Hostile run records: deep JSON, numbers a double cannot hold, wrongly typed elements are refused with file
// and line; and whatever strings a record holds, `ezskiros plot` writes its two PNGs and nothing else runs
// (docs/hardening.md, "Records and plots").
#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>

#include "../command_runner.hpp"
#include "ezskiros/app/view_commands.hpp"
#include "ezskiros/ontology/diagnostics.hpp"
#include "record_file.hpp"
#include "record_fixture.hpp"

using ezs::viewer::read_record;

namespace {
std::string refusal(const std::string& name, const std::string& text) {
  const std::string path = ezs_test::write_file(name, text);
  try {
    (void)read_record(path);
  } catch (const ezs::ontology::InputError& e) {
    return std::string(e.what()).substr(path.size());
  }
  return "no error";
}
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}
}  // namespace

TEST_CASE("deep JSON, huge numbers and wrongly typed elements are refused, never a crash") {
  CHECK(refusal("deep.json", "{\"a\":\n" + std::string(100000, '[')) ==
        ":2: error: not a run record: JSON nested more than 64 deep (docs/hardening.md, \"Limits\")");
  CHECK(refusal("huge.json", replaced(ezs_test::minimal_record(), "\"seed\": 1", "\"seed\": 1e400")) ==
        ":3: error: not a run record: number 1e400 is out of range");
  CHECK(refusal("joint_type.json", replaced(ezs_test::minimal_record(), "\"joints\": [0.6]", "\"joints\": [\"x\"]")) ==
        ":20: error: /samples/1/joints/0: expected a number, found \"x\"");
  CHECK(refusal("node_type.json",
                replaced(ezs_test::minimal_record(), "\"node\": \"demo/pick@4/move_arm#2\"", "\"node\": 7")) ==
        ":14: error: /trajectories/0/node: expected a string, found 7");
  CHECK(
      refusal("tcp_type.json", replaced(ezs_test::minimal_record(), "\"tcp_path\": [[0,0,0]]", "\"tcp_path\": [1]")) ==
      ":15: error: /trajectories/0/tcp_path/0: a tool path point is [x, y, z] (3 numbers)");
  CHECK(refusal("tree_type.json",
                replaced(ezs_test::minimal_record(), "\"events\":", "\"tree\": {\"node\": 1},\n\"events\":"))
            .find("/tree: expected an array") != std::string::npos);
  CHECK(refusal("tree_node.json", replaced(ezs_test::minimal_record(),
                                           "\"events\":", "\"tree\": [{\"node\": 1, \"parent\": \"\"}],\n\"events\":"))
            .find("/tree/0/node: expected a string, found 1") != std::string::npos);
}

TEST_CASE("fuzz regression: a shape without \"pose\" (a const json's operator[] on a missing key)") {
  std::ifstream in(std::string(EZS_VIEWER_SOURCE_DIR) + "/fuzz_record_shape_without_pose.json", std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  CHECK(refusal("no_pose.json", text.str()) == ":10: error: /scene/objects/0/shape: missing \"pose\"");
  CHECK(refusal("no_shape.json", replaced(ezs_test::minimal_record(), "\"shape\": {", "\"shap\": {")) ==
        ":9: error: /scene/objects/0: missing \"shape\"");
}

TEST_CASE("property: random strings in every record field, plot writes only its PNGs and runs nothing") {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) {
    MESSAGE("gnuplot is not installed: skipped");
    return;
  }
  const std::filesystem::path dir = std::filesystem::path(EZS_VIEWER_TEST_DIR) / "hostile_plot";
  const std::filesystem::path sentinel = dir / "PWNED";
  std::mt19937 rng(20261215u);
  // What would run if a string became gnuplot program text: a line break then a command, backquotes, a
  // macro, the datablock terminator, quotes of both kinds.
  const std::vector<std::string> attacks = {"\nsystem \"touch " + sentinel.string() + "\"\n",
                                            "`touch " + sentinel.string() + "`",
                                            "'\nsystem 'touch " + sentinel.string() + "'\n'",
                                            "\"\nEOD\nsystem \"touch " + sentinel.string() + "\"\n",
                                            "@x",
                                            "\r",
                                            "\\",
                                            "\xe2\x80\xae",
                                            "é"};
  auto text = [&] {
    std::string s;
    for (int n = 1 + static_cast<int>(rng() % 4); n > 0; --n)
      s += rng() % 2 == 0 ? attacks[rng() % attacks.size()] : std::string(1, static_cast<char>(' ' + rng() % 94));
    return s;
  };
  for (int round = 0; round < 6; ++round) {
    CAPTURE(round);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    nlohmann::json j = nlohmann::json::parse(ezs_test::minimal_record());
    j["outcome"] = text();
    j["scene"]["joints"][0]["name"] = text();
    j["scene"]["links"][0]["name"] = text();
    j["scene"]["objects"][0]["label"] = text();
    j["events"][0]["node"] = text();
    j["events"][0]["state"] = text();
    j["trajectories"][0]["node"] = text();
    j["world_changes"][0]["change"] = text();
    j["samples"][1]["held"] = text();
    j["messages"] = nlohmann::json::array({{{"t", 0}, {"text", text()}}});
    const std::string record = (dir / "run.json").string();
    std::ofstream(record, std::ios::binary) << j.dump(1);
    const auto r = ezs_test::run_command(ezs::app::plot_command(), {record});
    CHECK(r.code == 0);
    CAPTURE(r.err);
    std::set<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(dir)) files.insert(e.path().filename().string());
    CHECK(files == std::set<std::string>{"run.json", "run-joints.png", "run-planning.png"});
    CHECK_FALSE(std::filesystem::exists(sentinel));
  }
}
