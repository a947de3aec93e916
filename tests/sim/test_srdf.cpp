// A robot's SRDF says which of its links touch by design (srdf.hpp, ArmModel::ignore_collisions): the pairs it
// disables are never checked against each other. Without it a robot whose links touch at every configuration (a
// cable guide, a camera bracket) was in collision everywhere, and no motion could be planned.
#include <doctest/doctest.h>
#include <random>
#include <stdexcept>
#include <string>

#include "edited_arm.hpp"
#include "ezskiros/planner/arm_model.hpp"
#include "ezskiros/planner/srdf.hpp"
#include "ezskiros/sim/ode_collision_checker.hpp"

using ezs::planner::ArmModel;
using ezs::planner::read_srdf;
using ezs_test::EditedArm;

namespace {

/// An SRDF of `body` (the elements inside <robot name="ezs_ur5">, or a whole document when it starts with '<?'),
/// in a temporary file of its own (NAME.srdf).
struct SrdfFile : ezs_test::TempFile {
  SrdfFile(const std::string& name, const std::string& body)
      : TempFile(name + ".srdf", body.rfind("<?", 0) == 0
                                     ? body
                                     : "<?xml version=\"1.0\"?>\n<robot name=\"ezs_ur5\">\n" + body + "</robot>\n") {}
};

EditedArm cable_guide_arm() {
  return EditedArm("cable_guide",
                   [](std::string& urdf) { ezs_test::add_before_tcp_joint(urdf, ezs_test::kCableGuide); });
}

/// What reading the SRDF `body` into the cable-guide arm is refused with; empty when it is read.
std::string srdf_error(const std::string& name, const std::string& body) {
  const EditedArm edited = cable_guide_arm();
  ArmModel arm = ArmModel::from_urdf(edited.path, "tcp");
  const SrdfFile srdf(name, body);
  try {
    arm.ignore_collisions(read_srdf(srdf.path));
  } catch (const std::runtime_error& e) {
    std::string what = e.what();
    // The temporary file's name is the process's: the message from the directory on.
    const auto at = what.find(srdf.path);
    if (at != std::string::npos) what.replace(at, srdf.path.size(), "F.srdf");
    const auto urdf = what.find(edited.path);
    if (urdf != std::string::npos) what.replace(urdf, edited.path.size(), "F.urdf");
    return what;
  }
  return "";
}

}  // namespace

TEST_CASE("a cable guide that touches wrist_2_link by design is in collision everywhere, until the SRDF allows it") {
  const EditedArm edited = cable_guide_arm();
  ArmModel arm = ArmModel::from_urdf(edited.path, "tcp");
  CHECK(ezs::sim::OdeCollisionChecker(arm, {}).describe(arm.zero()) == "cable_guide touches wrist_2_link");
  {
    // Everywhere: with only that pair checked (every link disabled by default, the pair enabled), it touches at
    // every configuration drawn (other pairs touch at some: the arm folded onto itself).
    std::string only_the_pair;
    for (const auto& l : arm.links()) only_the_pair += "<disable_default_collisions link=\"" + l.name + "\"/>";
    only_the_pair += R"(<enable_collisions link1="cable_guide" link2="wrist_2_link"/>)";
    ArmModel isolated = ArmModel::from_urdf(edited.path, "tcp");
    const SrdfFile srdf("only_the_pair", only_the_pair);
    isolated.ignore_collisions(read_srdf(srdf.path));
    const ezs::sim::OdeCollisionChecker checker(isolated, {});
    std::mt19937_64 rng(7);
    for (int i = 0; i < 50; ++i) {
      ezs::planner::Joints q(arm.dof());
      for (int j = 0; j < arm.dof(); ++j)
        q[j] = std::uniform_real_distribution<double>(arm.limits()[static_cast<std::size_t>(j)].lower,
                                                      arm.limits()[static_cast<std::size_t>(j)].upper)(rng);
      CHECK(checker.describe(q) == "cable_guide touches wrist_2_link");
    }
  }
  const SrdfFile srdf("cable_guide", R"(<disable_collisions link1="cable_guide" link2="wrist_2_link" reason="Always"/>)"
                                     "\n");
  arm.ignore_collisions(read_srdf(srdf.path));
  CHECK(arm.warnings().empty());
  const ezs::sim::OdeCollisionChecker checker(arm, {});
  CHECK(checker.describe(arm.zero()) == "");
  // The pair is skipped, not the links: the guide is still checked against every other link not adjacent to it.
  const auto guide = [&] {
    for (std::size_t i = 0; i < arm.links().size(); ++i)
      if (arm.links()[i].name == "cable_guide") return static_cast<int>(i);
    return -1;
  }();
  REQUIRE(guide >= 0);
  for (std::size_t i = 0; i < arm.links().size(); ++i)
    CHECK(arm.self_collision_ignored(guide, static_cast<int>(i)) ==
          (arm.links()[i].name == "wrist_2_link" || arm.adjacent(guide, static_cast<int>(i))));
}

TEST_CASE(
    "an SRDF's rules as MoveIt reads them: a default for a link, a pair enabled against it, the later rule wins") {
  const EditedArm edited = cable_guide_arm();
  const auto contact = [&](const std::string& rules) {
    ArmModel arm = ArmModel::from_urdf(edited.path, "tcp");
    const SrdfFile srdf("rules", rules);
    arm.ignore_collisions(read_srdf(srdf.path));
    return ezs::sim::OdeCollisionChecker(arm, {}).describe(arm.zero());
  };
  // Checked against no other link by default.
  CHECK(contact(R"(<disable_default_collisions link="cable_guide"/>)") == "");
  // ... except a pair enabled, before or after the default.
  CHECK(contact(R"(<disable_default_collisions link="wrist_2_link"/><enable_collisions link1="wrist_2_link" )"
                R"(link2="cable_guide"/>)") == "cable_guide touches wrist_2_link");
  CHECK(contact(R"(<enable_collisions link1="cable_guide" link2="wrist_2_link"/>)"
                R"(<disable_default_collisions link="cable_guide"/>)") == "cable_guide touches wrist_2_link");
  // For one pair, the later rule.
  CHECK(contact(R"(<disable_collisions link1="cable_guide" link2="wrist_2_link"/>)"
                R"(<enable_collisions link1="wrist_2_link" link2="cable_guide"/>)") ==
        "cable_guide touches wrist_2_link");
  CHECK(contact(R"(<enable_collisions link1="wrist_2_link" link2="cable_guide"/>)"
                R"(<disable_collisions link1="cable_guide" link2="wrist_2_link"/>)") == "");
  // A pair of other links changes nothing; the groups, states and end effectors of a MoveIt SRDF are not read.
  CHECK(contact(R"(<group name="manipulator"><chain base_link="base_link" tip_link="tool0"/></group>)"
                R"(<disable_collisions link1="base_link" link2="wrist_3_link" reason="Never"/>)") ==
        "cable_guide touches wrist_2_link");
}

TEST_CASE("an SRDF that cannot be used is refused with its file and line") {
  CHECK(srdf_error("unknown_link", "\n\n<disable_collisions link1=\"cable_guide\" link2=\"wrist_9_link\"/>\n") ==
        "F.srdf:5: error: no link 'wrist_9_link' in F.urdf (an SRDF's collision rules name the URDF's links)");
  CHECK(srdf_error("no_link2", "<disable_collisions link1=\"cable_guide\"/>\n") ==
        "F.srdf:3: error: <disable_collisions> without a link2 attribute: it names no link");
  CHECK(srdf_error("no_link", "<disable_default_collisions/>\n") ==
        "F.srdf:3: error: <disable_default_collisions> without a link attribute: it names no link");
  CHECK(srdf_error("not_robot", "<?xml version=\"1.0\"?>\n<launch>\n</launch>\n") ==
        "F.srdf:2: error: not an SRDF: its root element is not <robot> (MoveIt's semantic robot description)");
  CHECK(srdf_error("not_xml", "<disable_collisions link1=\"a\"\n").find("F.srdf:4: error: not well-formed XML") == 0);
  // A link name is shown on one line whatever it holds (the message goes to a terminal).
  CHECK(srdf_error("newline", "<disable_collisions link1=\"cable_guide\" link2=\"a&#10;error: b\"/>\n") ==
        "F.srdf:3: error: no link 'a<U+000A>error: b' in F.urdf (an SRDF's collision rules name the URDF's links)");
}

TEST_CASE("an SRDF never loads what an entity names: the file stays unread, and the rule names no link") {
  const ezs_test::TempFile secret("srdf_secret.txt", "wrist_2_link");
  const std::string error =
      srdf_error("entity", "<?xml version=\"1.0\"?>\n<!DOCTYPE robot [<!ENTITY x SYSTEM \"file://" + secret.path +
                               "\">]>\n<robot name=\"ezs_ur5\">\n<disable_collisions link1=\"cable_guide\" "
                               "link2=\"&x;\"/>\n</robot>\n");
  CHECK(error.find("wrist_2_link") == std::string::npos);
  CHECK(error.rfind("F.srdf:", 0) == 0);
}

TEST_CASE("an SRDF written for another robot is read, with a warning naming both") {
  const EditedArm edited = cable_guide_arm();
  ArmModel arm = ArmModel::from_urdf(edited.path, "tcp");
  const SrdfFile srdf("other_robot",
                      "<?xml version=\"1.0\"?>\n<robot name=\"panda\">\n<disable_collisions "
                      "link1=\"cable_guide\" link2=\"wrist_2_link\"/>\n</robot>\n");
  arm.ignore_collisions(read_srdf(srdf.path));
  REQUIRE(arm.warnings().size() == 1);
  CHECK(arm.warnings().front() ==
        srdf.path + ":2: the SRDF is for robot 'panda', and " + edited.path + " is robot 'ezs_ur5'");
  CHECK_FALSE(ezs::sim::OdeCollisionChecker(arm, {}).in_collision(arm.zero()));
}
