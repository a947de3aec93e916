#include "ezskiros/runtime/processors.hpp"

namespace ezs::runtime {

Status tick_in_order(std::vector<std::unique_ptr<BehaviourNode>>& children, std::size_t& index) {
  for (; index < children.size(); ++index) {
    const Status s = children[index]->tick();
    if (s != Status::success) return s;
  }
  index = 0;
  return Status::success;
}

Status SequenceStar::on_start() {
  index_ = 0;
  return Status::running;
}

Status SequenceStar::on_tick() {
  return tick_in_order(children_, index_);
}

}  // namespace ezs::runtime
