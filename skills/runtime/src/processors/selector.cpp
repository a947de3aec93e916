#include "ezskiros/runtime/processors.hpp"

namespace ezs::runtime {

Status Selector::on_tick() {
  for (std::size_t i = 0; i < children_.size(); ++i) {
    const Status s = children_[i]->tick();
    if (s != Status::failure) {
      preempt_children(i + 1, "an earlier child of the selector succeeded or is running");
      return s;
    }
  }
  return Status::failure;
}

}  // namespace ezs::runtime
