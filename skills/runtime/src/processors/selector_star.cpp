#include "ezskiros/runtime/processors.hpp"

namespace ezs::runtime {

Status SelectorStar::on_start() {
  index_ = 0;
  return Status::running;
}

Status SelectorStar::on_tick() {
  for (; index_ < children_.size(); ++index_) {
    const Status s = children_[index_]->tick();
    if (s != Status::failure) {
      preempt_children(index_ + 1, "an earlier child of the selector succeeded or is running");
      return s;
    }
  }
  index_ = 0;
  return Status::failure;
}

}  // namespace ezs::runtime
