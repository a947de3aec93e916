#include "ezskiros/runtime/processors.hpp"

namespace ezs::runtime {

Status ParallelFf::on_start() {
  succeeded_.assign(children_.size(), false);
  return Status::running;
}

Status ParallelFf::on_tick() {
  bool all = true;
  for (std::size_t i = 0; i < children_.size(); ++i) {
    if (succeeded_[i]) continue;
    const Status s = children_[i]->tick();
    if (s == Status::failure) {
      preempt_children(0, "a parallel sibling failed");
      return Status::failure;
    }
    succeeded_[i] = s == Status::success;
    all = all && succeeded_[i];
  }
  return all ? Status::success : Status::running;
}

}  // namespace ezs::runtime
