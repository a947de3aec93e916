// What the tests of the launch warnings about trees share (test_description_warnings.cpp,
// test_sequence_restarts.cpp): skills that move a robot between locations, and the warnings a check reports.
#pragma once

#include <doctest/doctest.h>

#include <string>
#include <vector>

#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

#include "ezskiros/runtime/launch_trees.hpp"

namespace travel {

// Leave's post is about the robot's old place; Arrive's about the new one.
struct Leave : ezs::Skill<Leave> {
  static constexpr std::string_view name = "leave";
  EZS_REQUIRED(cora::Robot, Robot);
  EZS_REQUIRED(skiros::Location, From);
  constexpr void description() {
    pre += Robot.at(From);
    post += ~Robot.at(From);
  }
};
struct Arrive : ezs::Skill<Arrive> {
  static constexpr std::string_view name = "arrive";
  EZS_REQUIRED(cora::Robot, Robot);
  EZS_REQUIRED(skiros::Location, To);
  constexpr void description() { post += Robot.at(To); }
};
// A check: the robot is not there.
struct AwayFrom : ezs::Skill<AwayFrom> {
  static constexpr std::string_view name = "away_from";
  EZS_REQUIRED(cora::Robot, Robot);
  EZS_REQUIRED(skiros::Location, Place);
  constexpr void description() { pre += ~Robot.at(Place); }
};

}  // namespace travel

namespace ezs_test {

/// What `check` (check_description_warnings, check_sequence_restarts) reports on the trees of `registry` and
/// `task`, as "code file:line: message", each a warning. The trees build without problems.
template <class Check>
std::vector<std::string> tree_warnings(const ezs::runtime::SkillRegistry& registry, const ezs::runtime::Task* task,
                                       Check check) {
  ezs::runtime::Report report;
  const auto trees = ezs::runtime::build_launch_trees(task, registry, {}, report);
  REQUIRE(report.problems.empty());
  check(registry, trees, report);
  std::vector<std::string> out;
  for (const auto& p : report.problems) {
    CHECK(p.severity == ezs::runtime::Severity::warning);
    out.push_back(p.code + " " + p.file + ":" + std::to_string(p.line) + ": " + p.message);
  }
  return out;
}

}  // namespace ezs_test
