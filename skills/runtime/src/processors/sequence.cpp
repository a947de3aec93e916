#include "ezskiros/runtime/processors.hpp"

namespace ezs::runtime {

Status Sequence::on_tick() {
  for (std::size_t i = 0; i < children_.size(); ++i) {
    const Status s = children_[i]->tick();
    if (s != Status::success) {
      preempt_children(i + 1, "an earlier child of the sequence did not succeed");
      return s;
    }
  }
  return Status::success;
}

}  // namespace ezs::runtime
