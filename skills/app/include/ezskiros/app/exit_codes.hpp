// The exit codes of every ezskiros command and launcher: one table (docs/commands.md#exit-codes).
#pragma once

namespace ezs::app {

enum exit_code : int {
  ok = 0,              // done: written, clean, the task succeeded
  problems = 1,        // the command ran and found problems: check reported errors, run was refused or failed
  unusable_input = 2,  // an input file cannot be read or is not what it must be; nothing was written
  partly_written = 3,  // gen replaced the header but not its digest (the pair does not compile until regenerated)
  usage = 64,          // the command line is wrong (sysexits' EX_USAGE); the usage text says what it takes
  // 128 + N: the run was stopped by signal N (130 for SIGINT, 143 for SIGTERM) after preempting the task.
};

}  // namespace ezs::app
