// `ezskiros run` and `ezskiros demo`: the launch-time checks, then the task in the simulated workcell, with
// progress on the terminal and, with --record, the run as data.
#pragma once

#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ezskiros/library/sim_environment.hpp"
#include "ezskiros/runtime/check_command.hpp"

namespace ezs::library {

struct RunOptions {
  runtime::LaunchOptions launch;
  std::string record;  // a JSON file to write the run to (docs/record-format.md), or empty
  std::uint64_t seed = 1;
  bool quiet = false;
  std::optional<Disturbance> disturbance;             // for tests: knock the held object out at a time
  const runtime::SkillRegistry* skills = nullptr;     // the skills the task may use (default: the library)
  std::function<void(const std::string&)> on_record;  // after the record was written
};

struct RunOutcome {
  int exit_code = 2;  // 0 the task succeeded; 1 refused at launch or the task failed; 2 unusable input
  runtime::Report report;
  runtime::ExecutionResult result;
  bool simulated = false;  // false when the launch checks refused the run
  std::unique_ptr<runtime::LoadedLaunch> loaded;
  std::unique_ptr<SimEnvironment> environment;
};

RunOutcome run_session(const RunOptions& options, std::ostream& out, std::ostream& err);

int run_main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
             const runtime::SkillRegistry* skills = nullptr);
/// Called with the record's path after it was written (the app writes the replay page next to it).
using RecordWritten = std::function<void(const std::string& record_path)>;

/// The demo always records: to --record FILE, default `demo-record.json` in the working directory.
int demo_main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
              const RecordWritten& on_record = {});

}  // namespace ezs::library
