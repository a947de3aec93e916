#include "ezskiros/runtime/processors.hpp"

namespace ezs::runtime {

Status ParallelFs::on_tick() {
  for (auto& c : children_) {
    const Status s = c->tick();
    if (s != Status::running) {
      preempt_children(0, s == Status::success ? "a parallel sibling succeeded" : "a parallel sibling failed");
      return s;
    }
  }
  return children_.empty() ? Status::success : Status::running;
}

}  // namespace ezs::runtime
