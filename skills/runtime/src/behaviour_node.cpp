#include "ezskiros/runtime/behaviour_node.hpp"

namespace ezs::runtime {

const char* to_string(Status s) {
  switch (s) {
    case Status::running:
      return "running";
    case Status::success:
      return "success";
    case Status::failure:
      return "failure";
  }
  return "?";
}

Status BehaviourNode::tick() {
  if (phase_ == phase::finished) phase_ = phase::idle;  // visited again: it starts again
  detail_.clear();
  Status s = Status::running;
  if (phase_ == phase::idle) {
    phase_ = phase::running;
    announce(Status::running);  // before on_start: what it does (a plan, a message) belongs to this node
    s = on_start();
  }
  if (s == Status::running) s = on_tick();
  if (s != Status::running) phase_ = phase::finished;
  status_ = s;
  announce(s);
  return s;
}

void BehaviourNode::preempt(const std::string& why) {
  if (phase_ != phase::running) return;
  preempt_children(0, why);
  on_preempt(why);
  phase_ = phase::finished;
  status_ = Status::failure;
  detail_ = "preempted: " + why;
  if (run_.first_failure.empty()) run_.first_failure = path_ + ": " + detail_;
  announce(Status::failure);
}

Status BehaviourNode::fail(std::string why) {
  detail_ = std::move(why);
  if (!detail_.empty() && run_.first_failure.empty()) run_.first_failure = path_ + ": " + detail_;
  return Status::failure;
}

void BehaviourNode::preempt_children(std::size_t from, const std::string& why) {
  for (std::size_t i = children_.size(); i > from; --i) children_[i - 1]->preempt(why);
}

void BehaviourNode::message(const std::string& text) {
  run_.observer.on_message(run_.time(), path_, text);
}

void BehaviourNode::announce(Status s) {
  if (announced_ && announced_status_ == s) return;
  announced_ = true;
  announced_status_ = s;
  run_.observer.on_state(run_.time(), path_, s, detail_);
}

}  // namespace ezs::runtime
