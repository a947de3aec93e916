// What compiles but is usually a mistake, warned about at launch (description_warnings.cpp): exact messages,
// at the line of the condition.
#include <doctest/doctest.h>

#include <ezskiros/ezskiros.hpp>
#include <ezskiros/library/registry.hpp>
#include <ezskiros/onto/skiros.hpp>

#include "ezskiros/runtime/description_warnings.hpp"
#include "tree_warning_fixtures.hpp"

namespace {

using travel::Arrive;
using travel::Leave;

constexpr unsigned kTwiceLine = __LINE__ + 7;  // the second Robot.at(Start)
struct Drive : ezs::Skill<Drive> {
  static constexpr std::string_view name = "drive";
  EZS_REQUIRED(cora::Robot, Robot);
  EZS_REQUIRED(skiros::Location, Start);
  constexpr void description() {
    pre += Robot.at(Start);
    pre += Robot.at(Start);
    post += Robot.at(Start);  // pre-and-post
  }
};

// Relocate promises the robot at Target, which Arrive gives; and Home containing Start, which nothing gives.
constexpr unsigned kHomeLine = __LINE__ + 9;
struct Relocate : ezs::Skill<Relocate> {
  static constexpr std::string_view name = "relocate";
  EZS_REQUIRED(cora::Robot, Robot);
  EZS_REQUIRED(skiros::Location, Start);
  EZS_REQUIRED(skiros::Location, Target);
  EZS_REQUIRED(skiros::Location, Home);
  constexpr void description() {
    post += Robot.at(Target);
    post += Home.contain(Start);
  }
  constexpr auto expand() const {
    return ezs::sequence_star(ezs::child<Leave>(ezs::remap<"From">(Start)),
                              ezs::child<Arrive>(ezs::remap<"To">(Target)));
  }
};

// A tree built at start: arrive only where Direct is true. Target containing Start, in neither trace.
constexpr unsigned kDetourTargetLine = __LINE__ + 8;
struct Detour : ezs::Skill<Detour> {
  static constexpr std::string_view name = "detour";
  EZS_REQUIRED(cora::Robot, Robot);
  EZS_REQUIRED(skiros::Location, Start);
  EZS_REQUIRED(skiros::Location, Target);
  EZS_REQUIRED(ezs::xsd::boolean, Direct, true);
  constexpr void description() {
    post += Robot.at(Target);
    post += ~Robot.at(Start);
    post += Target.contain(Start);
  }
  ezs::any_tree expand(const ezs::StartValues& v) const {
    if (v.flag(Direct))
      return ezs::sequence_star(ezs::child<Leave>(ezs::remap<"From">(Start)),
                                ezs::child<Arrive>(ezs::remap<"To">(Target)));
    return ezs::sequence_star(ezs::child<Leave>(ezs::remap<"From">(Start)));
  }
};

std::vector<std::string> warnings(const ezs::runtime::SkillRegistry& registry,
                                  const ezs::runtime::Task* task = nullptr) {
  return ezs_test::tree_warnings(registry, task, ezs::runtime::check_description_warnings);
}

const std::string here = __FILE__;

}  // namespace

TEST_CASE("duplicate-condition and pre-and-post: the same condition twice, and a condition that holds throughout") {
  ezs::runtime::SkillRegistry registry;
  registry.add<Drive>();
  CHECK(warnings(registry) ==
        std::vector<std::string>{
            "duplicate-condition " + here + ":" + std::to_string(kTwiceLine) +
                ": skill 'drive': pre-condition Robot.skiros:at(Start) is written twice (first at line " +
                std::to_string(kTwiceLine - 1) + ")",
            "pre-and-post " + here + ":" + std::to_string(kTwiceLine + 1) +
                ": skill 'drive': Robot.skiros:at(Start) is both a pre-condition (line " +
                std::to_string(kTwiceLine - 1) +
                ") and a post-condition: a condition that holds throughout is a hold condition",
            "pre-and-post " + here + ":" + std::to_string(kTwiceLine + 1) +
                ": skill 'drive': Robot.skiros:at(Start) is both a pre-condition (line " + std::to_string(kTwiceLine) +
                ") and a post-condition: a condition that holds throughout is a hold condition"});
}

TEST_CASE("post-not-established: a compound's post-condition no child gives, through the remaps") {
  ezs::runtime::SkillRegistry registry;
  registry.add<Leave>();
  registry.add<Arrive>();
  registry.add<Relocate>();
  CHECK(warnings(registry) ==
        std::vector<std::string>{"post-not-established " + here + ":" + std::to_string(kHomeLine) +
                                 ": compound skill 'relocate': no child of its tree establishes its post-condition "
                                 "Home.skiros:contain(Start) (no child's post-condition says so, and no child "
                                 "without post-conditions is given both its parameters)"});
}

TEST_CASE("post-not-established: a tree built at start, each launch trace") {
  ezs::runtime::SkillRegistry registry;
  registry.add<Leave>();
  registry.add<Arrive>();
  registry.add<Detour>();
  CHECK(
      warnings(registry) ==
      std::vector<std::string>{"post-not-established " + here + ":" + std::to_string(kDetourTargetLine) +
                                   ": compound skill 'detour': no child of its tree establishes its post-condition "
                                   "Robot.skiros:at(Target) (no child's post-condition says so, and no child without "
                                   "post-conditions is given both its parameters) (traced at launch with Direct=false)",
                               "post-not-established " + here + ":" + std::to_string(kDetourTargetLine + 2) +
                                   ": compound skill 'detour': no child of its tree establishes its post-condition "
                                   "Target.skiros:contain(Start) (no child's post-condition says so, and no child "
                                   "without post-conditions is given both its parameters)"});
}

TEST_CASE("the library's skills raise none of these warnings") {
  CHECK(warnings(ezs::library::registry()).empty());
}
