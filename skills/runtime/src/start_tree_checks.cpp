// Trees built at start at launch (docs/launch-checks.md#trees-built-at-start): each launch trace of a compound
// skill's `expand(const StartValues&)`, one per combination of the flags it reads, checked with the rules the
// compiler runs on `expand() const`. The real tree is checked again when the skill starts (skill_node.cpp).

#include <algorithm>
#include <set>
#include <tuple>
#include <utility>

#include "ezskiros/ontology/limits.hpp"
#include "ezskiros/runtime/launch_checker.hpp"

namespace ezs::runtime {

namespace {

/// Where a finding about the whole trace is reported: the skill's first parameter (expand() threw before it
/// built anything to point at), as the file and line a Problem takes.
std::pair<std::string, int> declared_at(const skill_info& s) {
  const source_line at = s.param_count > 0 ? s.params[0].at : no_source_line;
  return {at.file != nullptr ? at.file : "", static_cast<int>(at.line)};
}

}  // namespace

void check_start_trees(const LaunchTrees& trees, Report& report) {
  const std::set<const skill_info*> reached = trees.reached_from_task();
  // By name, not by the map's order (record addresses): the report is the same in every build.
  std::vector<std::pair<const skill_info*, const StartCompound*>> by_name;
  for (const auto& [info, start] : trees.built_at_start) by_name.emplace_back(info, &start);
  std::sort(by_name.begin(), by_name.end(), [](const auto& a, const auto& b) { return a.first->name < b.first->name; });
  for (const auto& [info, compound] : by_name) {
    const StartCompound& start = *compound;
    const std::string who = "compound skill '" + std::string(info->name) + "'";
    // A problem every trace has is reported once; one only some traces have names the flags they fixed.
    std::set<std::tuple<std::string, std::string, int, std::string>> seen;
    std::set<std::string> flags;
    for (const StartTrace& t : start.traces) {
      for (const auto& [k, v] : t.flags) flags.insert(k);
      const std::string with = t.traced_with();
      Report found;
      if (!t.failure.empty()) {
        const auto [file, line] = declared_at(*info);
        found.error("start-tree", file, line,
                    who + ": expand(const StartValues&) threw when traced at launch with stand-in values: " +
                        t.failure + " [docs/troubleshooting.md#start-tree]");
      } else {
        found = check_built_tree(*info, t.tree);
      }
      for (Problem& p : found.problems) {
        if (!seen.emplace(p.code, p.file, p.line, p.message).second) continue;
        const std::size_t ref = p.message.rfind(" [docs/");
        p.message.insert(ref == std::string::npos ? p.message.size() : ref, with);
        report.problems.push_back(std::move(p));
      }
    }
    // As for configured skills: a note where there was something to branch on, for a skill this launch can run.
    if (!flags.empty() && (!trees.task || reached.count(info) != 0)) {
      std::string keys;
      for (const auto& k : flags) keys += (keys.empty() ? "" : ", ") + k;
      report.notes.push_back(who + ": its tree is built when it starts; " + std::to_string(start.traces.size()) +
                             " trace(s) checked at launch, one per value of " + keys);
    }
    if (start.cut) {
      const auto [file, line] = declared_at(*info);
      report.warning("trace-bound", file, line,
                     who + ": its flags have more than " + std::to_string(ontology::limits::configuration_traces) +
                         " combinations; the first " + std::to_string(start.traces.size()) +
                         " were traced and checked (docs/hardening.md, \"Limits\")");
    }
  }
}

}  // namespace ezs::runtime
