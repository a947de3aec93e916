// The symbolic trace of configured compound skills (docs/launch-checks.md#configured-values): each read of the
// configuration is solved against the values given and the scene, each alternative of a choice is traced,
// and the configuration file's lines are in every message. One seeded mistake per test, exact messages.

#include <doctest/doctest.h>

#include <ezskiros/dsl/launch_tree.hpp>
#include <ezskiros/library/registry.hpp>

#include <stdexcept>
#include <string>

#include "../test_support.hpp"
#include "ezskiros/library/compiled_ontology.hpp"
#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/runtime/check_command.hpp"
#include "ezskiros/runtime/config_file.hpp"
#include "launch_fixture.hpp"

namespace {

using ezs::library::Place;
using ezs::library::WmSetProperties;
using ezs::library::WmSetRelation;

// The EzSkiROS paper's Listing 2, configured: the relation wm_set_relation sets, and what it relates, come from
// the launch configuration.
constexpr unsigned kRelateLine = __LINE__ + 6;  // the child<WmSetRelation> call
struct Relate : ezs::Skill<Relate> {
  static constexpr std::string_view name = "relate";
  constexpr void description() {}
  ezs::any_tree expand(const ezs::LaunchConfig& c) const {
    return ezs::sequence(
        ezs::child<WmSetRelation>(ezs::specify<"Src">(c.get<sumo::Object>("relate.src")),
                                  ezs::specify<"Relation">(c.get<ezs::property_term>("relate.relation")),
                                  ezs::specify<"Dst">(c.get<sumo::Object>("relate.dst"))));
  }
};

// A choice: careful mode places the object twice in a sequence, which contradicts itself (the second place
// needs the gripper to hold what the first let go of); a bounded weight.
constexpr unsigned kModeLine = __LINE__ + 7;  // the choice
struct Handle : ezs::Skill<Handle> {
  static constexpr std::string_view name = "handle";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {}
  ezs::any_tree expand(const ezs::LaunchConfig& c) const {
    if (c.choice("handle.mode", {"quick", "careful"}, "quick") == "careful") {
      const auto spot = c.get<skiros::Location>("handle.spot", {.fallback = "skiros:TableSpot-7"});
      return ezs::sequence(ezs::child<Place>(ezs::specify<"PlacingLocation">(spot)),
                           ezs::child<Place>(ezs::specify<"PlacingLocation">(spot)));
    }
    const auto weight = c.get<ezs::xsd::float_>("handle.weight", {.fallback = "0.2", .min = 0.01, .max = 5.0});
    return ezs::sequence(ezs::child<WmSetProperties>(
        ezs::remap<"Src">(Object), ezs::specify<"Property">(skiros::Weight{}), ezs::specify<"Value">(weight)));
  }
};
constexpr unsigned kWeightLine = kModeLine + 5;

// Two places of the parent's object, each with the gripper it lets go of from configuration: where the two keys
// name one gripper, the second place needs what the first let go of.
constexpr unsigned kPlaceTwiceLine = __LINE__ + 10;  // the second child<Place>
struct PlaceTwice : ezs::Skill<PlaceTwice> {
  static constexpr std::string_view name = "place_twice";
  EZS_REQUIRED(skiros::Product, Object);
  EZS_REQUIRED(skiros::Location, Spot);
  constexpr void description() {}
  ezs::any_tree expand(const ezs::LaunchConfig& c) const {
    return ezs::sequence_star(
        ezs::child<Place>(ezs::remap<"PlacingLocation">(Spot),
                          ezs::specify<"Gripper">(c.get<rparts::GripperEffector>("twice.first"))),
        ezs::child<Place>(ezs::remap<"PlacingLocation">(Spot),
                          ezs::specify<"Gripper">(c.get<rparts::GripperEffector>("twice.second"))));
  }
};

// A value expand() cannot use: std::stoi throws on "many".
constexpr unsigned kRetriesLine = __LINE__ + 5;
struct Retry : ezs::Skill<Retry> {
  static constexpr std::string_view name = "retry";
  constexpr void description() {}
  ezs::any_tree expand(const ezs::LaunchConfig& c) const {
    const int count = std::stoi(c.get("retry.count", "1"));
    return ezs::retry_on_fail(count,
                              ezs::child<WmSetRelation>(ezs::specify<"Src">(c.get<skiros::Location>("retry.src")),
                                                        ezs::specify<"Relation">(skiros::contain{}),
                                                        ezs::specify<"Dst">(c.get<skiros::Product>("retry.dst"))));
  }
};

// Seven two-way choices: 128 combinations, past the bound of 64 traces.
constexpr unsigned kManyLine = __LINE__ + 7;  // the choice
struct Many : ezs::Skill<Many> {
  static constexpr std::string_view name = "many";
  constexpr void description() {}
  ezs::any_tree expand(const ezs::LaunchConfig& c) const {
    int n = 0;
    for (const char* k : {"many.a", "many.b", "many.c", "many.d", "many.e", "many.f", "many.g"})
      n += c.choice(k, {"x", "y"}, "x") == "y" ? 1 : 0;
    return ezs::retry_on_fail(
        n, ezs::child<ezs::library::GripperOpen>(ezs::specify<"Gripper">(
               c.get<rparts::GripperEffector>("many.gripper", {.fallback = "rparts:GripperEffector-5"}))));
  }
};

/// The library's skills and S: each test's report holds what S's checks find, nothing of the other test skills.
template <class S>
const ezs::runtime::SkillRegistry& skills() {
  static const ezs::runtime::SkillRegistry r = [] {
    ezs::runtime::SkillRegistry s = ezs::library::registry();
    s.add<S>();
    return s;
  }();
  return r;
}

const std::string kTest = "test_config_checks.cpp";

struct Checked {
  ezs::runtime::Report report;
  [[nodiscard]] std::string text() const { return ezs::runtime::format_text(report); }
  [[nodiscard]] const ezs::runtime::Problem& only(const std::string& code) const {
    return ezs_test::only_problem(report, code);
  }
};

/// The checks on the demo workcell with a task running `skill`, the configuration file `yaml` (if any) and
/// the --config values `overrides`.
template <class S>
Checked check(const ezs_test::TempDir& dir, const std::string& yaml,
              std::initializer_list<std::pair<std::string, std::string>> overrides = {}) {
  const std::string skill(S::name);
  const std::string args = skill == "handle" ? " Object=\"skiros:Product-9\" Gripper=\"rparts:GripperEffector-5\""
                           : skill == "place_twice" ? " Object=\"skiros:Product-9\" Spot=\"skiros:TableSpot-7\""
                                                    : "";
  dir.write("task.xml", "<task name=\"t\">\n  <skill type=\"" + skill + "\"" + args + "/>\n</task>\n");
  ezs::runtime::LaunchOptions o;
  o.scene = std::string(EZS_DEMO_DIR) + "/workcell.turtle";
  o.task = dir.file("task.xml");
  if (!yaml.empty()) {
    dir.write("config.yaml", yaml);
    o.config_file = dir.file("config.yaml");
  }
  for (const auto& [k, v] : overrides) o.config.set(k, v);
  const ezs::runtime::LoadedLaunch l = ezs::runtime::load_launch(o, EZS_PROJECT_ONTOLOGY);
  return {ezs::runtime::check_loaded(l, skills<S>(), ezs::library::compiled_ontology(), l.config).report};
}

std::string at(unsigned line) {
  return kTest + ":" + std::to_string(line);
}

}  // namespace

TEST_CASE("a relation and its elements from configuration are typed at launch (the paper's Listing 2)") {
  ezs_test::TempDir dir("config_relate");
  // The issue's own example: cora:robotPart needs a sumo:Device subject and a cora:Robot object.
  const Checked c =
      check<Relate>(dir, "relate:\n  src: skiros:Product-9\n  relation: cora:robotPart\n  dst: skiros:TableSpot-6\n");
  CHECK(c.report.count(ezs::runtime::Severity::error) == 2);
  const std::string cfg = dir.file("config.yaml");
  REQUIRE(c.report.problems.size() == 2);
  const auto& domain = c.report.problems[0];
  CHECK(domain.code == "term-relation");
  CHECK(domain.file == cfg);
  CHECK(domain.line == 2);
  CHECK(domain.message ==
        "compound skill 'relate', child 'wm_set_relation': Src skiros:Product-9 (configuration 'relate.src', given "
        "at " +
            cfg +
            ":2) (a skiros:Product) is outside the domain of Relation cora:robotPart (configuration "
            "'relate.relation', given at " +
            cfg + ":3) (sumo:Device)");
  CHECK(c.report.problems[1].message ==
        "compound skill 'relate', child 'wm_set_relation': Dst skiros:TableSpot-6 (configuration 'relate.dst', given "
        "at " +
            cfg +
            ":4) (a skiros:TableSpot) is outside the range of Relation cora:robotPart (configuration "
            "'relate.relation', given at " +
            cfg + ":3) (cora:Robot)");
  // The right property, the right way round: clean.
  CHECK(check<Relate>(dir, "relate:\n  src: skiros:TableSpot-6\n  relation: skiros:contain\n  dst: skiros:Product-9\n")
            .text() == "0 error(s), 0 warning(s)\n");
}

TEST_CASE("each read of the configuration is solved against the values and the scene") {
  ezs_test::TempDir dir("config_reads");
  const std::string cfg = dir.file("config.yaml");
  SUBCASE("a key never given, without a fallback") {
    const Checked c = check<Relate>(dir, "relate:\n  src: skiros:Product-9\n  relation: skiros:at\n");
    const auto& p = c.only("config-missing");
    CHECK(p.line == static_cast<int>(kRelateLine) + 2);
    CHECK(p.message ==
          "compound skill 'relate' reads configuration 'relate.dst' (an element of class sumo:Object), which is not "
          "given and has no fallback: give it in the --config-file or as --config relate.dst=VALUE");
  }
  SUBCASE("an element that is not in the scene, a property the ontology does not declare") {
    const Checked c =
        check<Relate>(dir, "relate:\n  src: skiros:Product-99\n  relation: skiros:sits_on\n  dst: skiros:Product-9\n");
    REQUIRE(c.report.problems.size() == 2);
    // In source order, whichever order the compiler evaluated the reads in (the arguments of one child<>).
    CHECK(c.report.problems[0].message ==
          "configuration 'relate.src' is skiros:Product-99, which is not in the scene (given at " + cfg +
              ":2; compound skill 'relate' reads it as an element of class sumo:Object at " + at(kRelateLine) + ")");
    CHECK(c.report.problems[0].line == 2);
    CHECK(c.report.problems[1].message ==
          "configuration 'relate.relation' is skiros:sits_on, which the ontology does not declare as a property "
          "(given at " +
              cfg + ":3; compound skill 'relate' reads it as a property at " + at(kRelateLine + 1) + ")");
  }
  SUBCASE("a literal outside its bounds, and one that is no number, given with --config") {
    const Checked c = check<Handle>(dir, "", {{"handle.weight", "7.5"}});
    const auto& p = c.only("configured-value");
    CHECK(p.file == std::string(__FILE__));
    CHECK(p.line == static_cast<int>(kWeightLine));
    CHECK(p.message ==
          "configuration 'handle.weight' is 7.5, outside 0.01..5 (given with --config; compound skill 'handle' reads "
          "it as a xsd:float at " +
              at(kWeightLine) + ")");
    CHECK(check<Handle>(dir, "handle.weight: heavy\n").only("configured-value").message ==
          "configuration 'handle.weight' is \"heavy\", which is not a number (given at " + cfg +
              ":1; compound skill 'handle' reads it as a xsd:float at " + at(kWeightLine) + ")");
  }
  SUBCASE("a choice given a value that is none of its alternatives") {
    CHECK(check<Handle>(dir, "handle.mode: gentle\n").only("configured-value").message ==
          "configuration 'handle.mode' is \"gentle\", which is not one of its alternatives (given at " + cfg +
              ":1; compound skill 'handle' reads it as one of quick, careful at " + at(kModeLine) + ")");
  }
  SUBCASE("an element of the wrong class") {
    const Checked c = check<Many>(dir, "many.gripper: skiros:Product-9\n");
    CHECK(c.only("configured-value").message ==
          "configuration 'many.gripper' is skiros:Product-9, a skiros:Product, not a rparts:GripperEffector (given "
          "at " +
              cfg + ":1; compound skill 'many' reads it as an element of class rparts:GripperEffector at " +
              at(kManyLine + 3) + ")");
  }
  SUBCASE("a key no skill reads: usually a misspelt one") {
    const Checked c = check<Handle>(dir, "handle.wieght: 0.3\n");
    const auto& p = c.only("config-unused");
    CHECK(p.severity == ezs::runtime::Severity::warning);
    CHECK(p.file == cfg);
    CHECK(p.line == 1);
    CHECK(p.message == "configuration 'handle.wieght' is read by no skill; did you mean 'handle.weight'?");
  }
  SUBCASE("a key only an alternative the configuration does not select reads need not be given") {
    CHECK(
        check<Relate>(dir, "relate:\n  src: skiros:TableSpot-6\n  relation: skiros:contain\n  dst: skiros:Product-9\n")
            .report.problems.empty());
  }
}

TEST_CASE("every alternative of a choice is traced, not only the one the configuration selects") {
  ezs_test::TempDir dir("config_branches");
  // quick is selected (the fallback); careful's tree places the object twice in a sequence.
  const Checked quick = check<Handle>(dir, "");
  const auto& p = quick.only("sibling-contradiction");
  CHECK(p.severity == ezs::runtime::Severity::error);
  CHECK(p.message ==
        "skill 'handle': child 'place' pre-condition 5 (on 'Gripper', line 63) contradicts post-condition 2 of the "
        "earlier sibling 'place' (line 66) (traced with handle.mode=careful) "
        "[docs/troubleshooting.md#sibling-contradiction]");
  // Selected, it is the running tree's: the same message, without saying which trace.
  CHECK(check<Handle>(dir, "handle.mode: careful\n").only("sibling-contradiction").message ==
        "skill 'handle': child 'place' pre-condition 5 (on 'Gripper', line 63) contradicts post-condition 2 of the "
        "earlier sibling 'place' (line 66) [docs/troubleshooting.md#sibling-contradiction]");
  CHECK(quick.report.notes ==
        std::vector<std::string>{"compound skill 'handle': 2 trace(s), one per alternative of handle.mode"});
}

TEST_CASE("the sibling rule takes configured element ids for elements, not for their spellings") {
  ezs_test::TempDir dir("config_elements");
  const std::string contradiction =
      "skill 'place_twice': child 'place' pre-condition 5 (on 'Gripper', line 63) contradicts post-condition 2 of "
      "the earlier sibling 'place' (line 66) [docs/troubleshooting.md#sibling-contradiction]";
  SUBCASE("one gripper, as a CURIE and as its IRI") {
    const Checked c =
        check<PlaceTwice>(dir,
                          "twice:\n  first: rparts:GripperEffector-5\n"
                          "  second: http://www.inf.ufrgs.br/phi-group/ontologies/RParts.owl#GripperEffector-5\n");
    const auto& p = c.only("sibling-contradiction");
    CHECK(p.line == static_cast<int>(kPlaceTwiceLine));
    CHECK(p.message == contradiction);
    // And the first place is of a cup the gripper does not hold (test_task_state.cpp).
    CHECK(c.only("unmet-pre-condition").severity == ezs::runtime::Severity::error);
    CHECK(c.report.problems.size() == 2);
  }
  SUBCASE("one gripper, as a CURIE twice") {
    CHECK(check<PlaceTwice>(dir, "twice:\n  first: rparts:GripperEffector-5\n  second: rparts:GripperEffector-5\n")
              .only("sibling-contradiction")
              .message == contradiction);
  }
  SUBCASE("two grippers: no contradiction (the second is not in the scene)") {
    const Checked c =
        check<PlaceTwice>(dir, "twice:\n  first: rparts:GripperEffector-5\n  second: rparts:GripperEffector-6\n");
    CHECK(c.only("configured-value").line == 3);
    CHECK(c.only("unmet-pre-condition").severity == ezs::runtime::Severity::error);  // the first place, as above
    CHECK(c.report.problems.size() == 2);
  }
}

TEST_CASE("a tree expand() cannot build with the configuration given is an error at the read") {
  ezs_test::TempDir dir("config_throw");
  const Checked c = check<Retry>(dir, "retry:\n  count: many\n  src: skiros:TableSpot-6\n  dst: skiros:Product-9\n");
  const auto& p = c.only("configured-tree");
  CHECK(p.line == static_cast<int>(kRetriesLine));
  CHECK(p.message == "compound skill 'retry': expand() threw \"stoi\" after reading the configuration here");
}

TEST_CASE("the traces are bounded, and the bound is reported") {
  ezs_test::TempDir dir("config_bound");
  const Checked c = check<Many>(dir, "");
  const auto& p = c.only("trace-bound");
  CHECK(p.line == static_cast<int>(kManyLine));
  CHECK(p.message ==
        "compound skill 'many': its choices have more than 64 combinations; the first 64 were traced and checked "
        "(docs/hardening.md, \"Limits\")");
  REQUIRE(c.report.notes.size() == 1);
  CHECK(c.report.notes[0] ==
        "compound skill 'many': 64 trace(s), one per alternative of many.a, many.b, many.c, many.d, many.e, many.f, "
        "many.g");
}

TEST_CASE("the configuration file: YAML with its lines, --config overrides it") {
  ezs_test::TempDir dir("config_file");
  ezs::LaunchConfig config;
  ezs::runtime::read_config_text("# a comment\nstow:\n  location: skiros:TableSpot-7\n  release: hold\nspeed: 0.5\n",
                                 "c.yaml", config);
  REQUIRE(config.entries().size() == 3);
  CHECK(config.find("stow.location")->value == "skiros:TableSpot-7");
  CHECK(config.find("stow.location")->from.line == 3);
  CHECK(config.find("stow.release")->from.line == 4);
  CHECK(config.find("speed")->from.file == "c.yaml");
  config.set("speed", "0.7");
  CHECK(config.find("speed")->value == "0.7");
  CHECK(config.find("speed")->from.file.empty());

  const auto refused = [](const std::string& text) {
    ezs::LaunchConfig c;
    try {
      ezs::runtime::read_config_text(text, "bad.yaml", c);
    } catch (const ezs::ontology::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK(refused("a: 1\nb: [1, 2]\n") ==
        "bad.yaml:2: error: configuration file gives 'b' a list; values are single strings or numbers");
  CHECK(refused("a: 1\na: 2\n") == "bad.yaml:2: error: configuration file gives 'a' twice (first at line 1)");
  CHECK(refused("a:\n") == "bad.yaml:1: error: configuration file gives 'a' no value");
  CHECK(refused("- a\n- b\n") ==
        "bad.yaml:1: error: configuration file must be a mapping of keys to values (key: value)");
  CHECK(refused("\"a b\": 1\n") ==
        "bad.yaml:1: error: configuration file has a key that is not a name (letters, digits, _ - . /)");
  CHECK(refused("a: 1\n---\nb: 2\n") ==
        "bad.yaml:2: error: configuration file holds more than one YAML document; give one mapping");
  CHECK(refused("a: {b: 1\n") == "bad.yaml:2: error: configuration file is not YAML: end of map flow not found");
  CHECK(refused(std::string("a: 1\0", 5)) ==
        "bad.yaml: error: configuration file holds a NUL byte; a configuration file is text");
  std::string deep;
  for (int i = 0; i < 20; ++i) deep += std::string(static_cast<std::size_t>(2 * i), ' ') + "k:\n";
  deep += std::string(40, ' ') + "k: 1\n";
  CHECK(refused(deep) == "bad.yaml:17: error: configuration file nests mappings more than 16 deep");
  // Aliases cannot make a small file a large tree.
  std::string laughs = "a0: &a0 {x: 1, y: 1}\n";
  for (int i = 1; i < 20; ++i)
    laughs += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " {x: *a" + std::to_string(i - 1) + ", y: *a" +
              std::to_string(i - 1) + "}\n";
  CHECK(refused(laughs).find("configuration file holds more than 10000 keys and values") != std::string::npos);
  CHECK(refused("") == "accepted");

  dir.write("missing.yaml", "");
  ezs::runtime::LaunchOptions o;
  o.scene = std::string(EZS_DEMO_DIR) + "/workcell.turtle";
  o.config_file = dir.file("nowhere.yaml");
  CHECK_THROWS_AS(ezs::runtime::load_launch(o, EZS_PROJECT_ONTOLOGY), ezs::ontology::InputError);
}

TEST_CASE("a configuration file that made yaml-cpp's LoadAll loop forever is read at once (found by fuzz_config)") {
  ezs::LaunchConfig config;
  ezs::runtime::read_config_text(",h", "fuzzed.yaml", config);
  CHECK(config.entries().empty());
}
