#include "ezskiros/runtime/processors.hpp"

namespace ezs::runtime {

Status RetryOnFail::on_start() {
  failures_ = 0;
  index_ = 0;
  return Status::running;
}

Status RetryOnFail::on_tick() {
  const Status s = tick_in_order(children_, index_);
  if (s != Status::failure) return s;
  index_ = 0;
  if (failures_++ == retries_)
    return fail(retries_ == 0 ? "failed; no retries" : "failed after " + std::to_string(retries_) + " retries");
  message("retrying (" + std::to_string(failures_) + " of " + std::to_string(retries_) + ")");
  return Status::running;  // every child starts again on the next tick
}

}  // namespace ezs::runtime
