// Each processor's tick rules (processors.hpp, docs/processors.md) with stub children: success, failure,
// running for N ticks, preemption order, retry counts, and re-evaluation of an earlier child that turns false.
#include <doctest/doctest.h>

#include "stub_nodes.hpp"

using ezs::node_kind;
using ezs::runtime::Status;
using ezs_test::Fixture;

using Log = std::vector<std::string>;

TEST_CASE("sequence: reactive, every tick starts at the first child, so an earlier check is evaluated again") {
  Fixture f(node_kind::sequence);
  bool ok = true;
  auto& check = f.add("check", 0, Status::success, &ok);
  auto& act = f.add("act", 3, Status::success);
  CHECK(f.root->tick() == Status::running);
  CHECK(f.root->tick() == Status::running);
  CHECK(check.starts == 2);  // finished on the first tick, started again on the second
  CHECK(act.starts == 1);
  ok = false;  // the condition turns false while act runs: the sequence fails and preempts act
  CHECK(f.root->tick() == Status::failure);
  CHECK(act.preempts == 1);
  CHECK_FALSE(act.running());
  CHECK(f.log == Log{"check.start", "check.tick", "act.start", "act.tick", "check.start", "check.tick", "act.tick",
                     "check.start", "check.tick", "act.preempt"});
}

TEST_CASE("sequence: success when every child succeeds in one tick, a failure ends it at that child") {
  Fixture ok(node_kind::sequence);
  ok.add("a", 0, Status::success);
  ok.add("b", 0, Status::success);
  CHECK(ok.root->tick() == Status::success);
  Fixture bad(node_kind::sequence);
  bad.add("a", 0, Status::failure);
  auto& b = bad.add("b", 0, Status::success);
  CHECK(bad.root->tick() == Status::failure);
  CHECK(b.starts == 0);
}

TEST_CASE("sequence_star: with memory, children that succeeded are not ticked again") {
  Fixture f(node_kind::sequence_star);
  auto& a = f.add("a", 0, Status::success);
  auto& b = f.add("b", 2, Status::success);
  CHECK(f.run_to_end() == 3);
  CHECK(f.root->status() == Status::success);
  CHECK(a.starts == 1);
  CHECK(a.ticks == 1);
  CHECK(b.ticks == 3);
}

TEST_CASE("sequence_star: the memory is reset when the node starts again") {
  Fixture f(node_kind::sequence_star);
  auto& a = f.add("a", 0, Status::success);
  f.add("b", 0, Status::failure);
  CHECK(f.root->tick() == Status::failure);
  CHECK(f.root->tick() == Status::failure);  // finished, ticked again: starts again from a
  CHECK(a.starts == 2);
}

TEST_CASE("selector: reactive, the first child that runs or succeeds ends the tick, later running ones are preempted") {
  Fixture f(node_kind::selector);
  bool first = false;
  auto& a = f.add("a", 0, Status::success, &first);
  auto& b = f.add("b", 5, Status::success);
  CHECK(f.root->tick() == Status::running);  // a fails, b runs
  CHECK(b.running());
  first = true;  // a now succeeds: the selector succeeds and preempts b
  CHECK(f.root->tick() == Status::success);
  CHECK(b.preempts == 1);
  CHECK(a.starts == 2);
}

TEST_CASE("selector: failure when every child fails") {
  Fixture f(node_kind::selector);
  f.add("a", 0, Status::failure);
  f.add("b", 1, Status::failure);
  CHECK(f.run_to_end() == 2);
  CHECK(f.root->status() == Status::failure);
}

TEST_CASE("selector_star: with memory, children that failed are not ticked again") {
  Fixture f(node_kind::selector_star);
  auto& a = f.add("a", 0, Status::failure);
  auto& b = f.add("b", 2, Status::success);
  CHECK(f.run_to_end() == 3);
  CHECK(f.root->status() == Status::success);
  CHECK(a.starts == 1);
  CHECK(b.ticks == 3);
}

TEST_CASE("parallel_ff: ticks every child, the first failure preempts the running ones") {
  Fixture f(node_kind::parallel_ff);
  auto& a = f.add("a", 5, Status::success);
  auto& b = f.add("b", 1, Status::failure);
  CHECK(f.root->tick() == Status::running);
  CHECK(f.root->tick() == Status::failure);
  CHECK(a.preempts == 1);
  CHECK(b.preempts == 0);  // it had finished
}

TEST_CASE("parallel_ff: success when every child has succeeded, a child that succeeded is not started again") {
  Fixture f(node_kind::parallel_ff);
  auto& quick = f.add("quick", 0, Status::success);
  auto& slow = f.add("slow", 3, Status::success);
  CHECK(f.run_to_end() == 4);
  CHECK(f.root->status() == Status::success);
  CHECK(quick.starts == 1);
  CHECK(slow.ticks == 4);
}

TEST_CASE("parallel_fs: the first child to finish ends the node with its status and preempts the others") {
  Fixture ok(node_kind::parallel_fs);
  auto& slow = ok.add("slow", 5, Status::failure);
  ok.add("fast", 1, Status::success);
  CHECK(ok.run_to_end() == 2);
  CHECK(ok.root->status() == Status::success);
  CHECK(slow.preempts == 1);
  Fixture bad(node_kind::parallel_fs);
  bad.add("slow", 5, Status::success);
  bad.add("fast", 0, Status::failure);
  CHECK(bad.root->tick() == Status::failure);
}

TEST_CASE("retry_on_fail n: n retries after the first attempt, each reported, then failure") {
  Fixture f(node_kind::retry_on_fail, 2);
  auto& a = f.add("a", 0, Status::failure);
  CHECK(f.run_to_end() == 3);
  CHECK(f.root->status() == Status::failure);
  CHECK(a.starts == 3);
  CHECK(f.observer.messages == Log{"p:retrying (1 of 2)", "p:retrying (2 of 2)"});
  CHECK(f.run.first_failure == "p: failed after 2 retries");
}

TEST_CASE("retry_on_fail: a retry starts every child again, success ends it") {
  Fixture f(node_kind::retry_on_fail, 3);
  bool second = false;
  auto& a = f.add("a", 0, Status::success);
  f.add("b", 0, Status::success, &second);
  CHECK(f.root->tick() == Status::running);  // b fails: retry
  second = true;
  CHECK(f.root->tick() == Status::success);
  CHECK(a.starts == 2);
}

TEST_CASE("retry_on_fail 0: one attempt") {
  Fixture f(node_kind::retry_on_fail, 0);
  auto& a = f.add("a", 0, Status::failure);
  CHECK(f.root->tick() == Status::failure);
  CHECK(a.starts == 1);
  CHECK(f.observer.messages.empty());
}

TEST_CASE("no_fail: a failure is success, running stays running") {
  Fixture f(node_kind::no_fail);
  f.add("a", 1, Status::failure);
  CHECK(f.root->tick() == Status::running);
  CHECK(f.root->tick() == Status::success);
}

TEST_CASE("preempt: running children first, the last started first, finished and idle ones are left alone") {
  Fixture f(node_kind::parallel_ff);
  f.add("a", 9, Status::success);
  f.add("b", 0, Status::success);
  f.add("c", 9, Status::success);
  CHECK(f.root->tick() == Status::running);
  f.log.clear();
  f.root->preempt("stopped from outside");
  CHECK(f.log == Log{"c.preempt", "a.preempt"});
  CHECK(f.root->status() == Status::failure);
  CHECK(f.run.first_failure == "c: preempted: stopped from outside");
  f.root->preempt("again");  // finished: nothing
  CHECK(f.log.size() == 2);
}

TEST_CASE("state changes are reported once each: start, then the end of the tick that changed the status") {
  Fixture f(node_kind::sequence_star);
  f.add("a", 1, Status::success);
  CHECK(f.run_to_end() == 2);
  CHECK(f.observer.states == Log{"p:running", "a:running", "a:success", "p:success"});
}
