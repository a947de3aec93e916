#include "ezskiros/runtime/processors.hpp"

namespace ezs::runtime {

Status NoFail::on_start() {
  index_ = 0;
  return Status::running;
}

Status NoFail::on_tick() {
  const Status s = tick_in_order(children_, index_);
  return s == Status::failure ? Status::success : s;
}

}  // namespace ezs::runtime
