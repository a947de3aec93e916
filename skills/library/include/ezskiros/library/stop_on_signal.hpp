// SIGINT and SIGTERM while a task runs preempt it instead of killing the process: the executor preempts every
// running node at its next tick, the run ends as "preempted", the record is written, and the command exits
// with 128 + the signal's number (130 for Ctrl-C, 143 for SIGTERM; docs/commands.md#exit-codes). A
// second signal ends the process at once, with 128 + its number.
#pragma once

#include "ezskiros/runtime/executor.hpp"

namespace ezs::library {

/// Routes SIGINT/SIGTERM to `executor.request_stop()` while it lives; restores the previous handlers after.
/// One at a time per process.
class StopOnSignal {
 public:
  explicit StopOnSignal(runtime::Executor& executor);
  ~StopOnSignal();
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  /// The signal that stopped the run, or 0.
  [[nodiscard]] int received() const;
};

}  // namespace ezs::library
