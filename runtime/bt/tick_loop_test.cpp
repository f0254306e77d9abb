#include <doctest/doctest.h>

#include <stdexcept>

#include "runtime/bt/bt.h"
#include "runtime/bt/test_support.h"

namespace btgc::bt {
namespace {

using namespace testing;

TEST_CASE(
    "the tick loop ticks at the fixed period of the backend's clock until the root completes") {
  ScriptedBackend b;
  b.actions[0] = {3, NodeStatus::Success};
  Tree tree(seq({act(0)}));
  RunOptions options;
  options.tick_period = 0.25;
  const RunResult result = run(tree, b, options);
  CHECK(result.status == NodeStatus::Success);
  CHECK_FALSE(result.timed_out);
  CHECK(result.ticks == 4);
  CHECK(result.time == doctest::Approx(0.75));
}

TEST_CASE("a run past its time limit stops with RUNNING and halts the running action") {
  ScriptedBackend b;
  b.actions[0] = {1000, NodeStatus::Success};
  Tree tree(rseq({act(0)}));
  RunOptions options;
  options.tick_period = 0.1;
  options.max_time = 1.0;
  const RunResult result = run(tree, b, options);
  CHECK(result.timed_out);
  CHECK(result.status == NodeStatus::Running);
  CHECK(result.ticks == 11);  // t = 0.0, 0.1, ..., 1.0
  CHECK(b.log == std::vector<std::string>{"t1 start A0", "t11 halt A0"});
}

TEST_CASE("a backend's fault stops the run at once as a FAILURE and halts the running action") {
  // A stalled simulation: ticking on, or settling after the failure, would crawl on in it.
  ScriptedBackend b;
  b.actions[0] = {1000, NodeStatus::Success};
  b.fault_from_tick = 3;
  Tree tree(rseq({act(0)}));
  RunOptions options;
  options.tick_period = 0.1;
  options.settle_time = 1.0;
  const RunResult result = run(tree, b, options);
  CHECK(result.status == NodeStatus::Failure);
  CHECK(result.fault == "the simulation stalled");
  CHECK_FALSE(result.timed_out);
  CHECK(result.ticks == 3);
  CHECK(result.time == doctest::Approx(0.2));  // no settling after the fault
  CHECK(b.log == std::vector<std::string>{"t1 start A0", "t3 halt A0"});
}

TEST_CASE("with a settle time, a FAILURE waits once for the world before it is final") {
  // The goal (C0) is sensed one advance after its precondition (C1) failed: without settling the
  // run fails at tick 1; with it, the world advances and the next tick sees the goal.
  ScriptedBackend b;
  b.conditions[0] = {false, true};
  b.conditions[1] = {false, false};
  Tree tree(rfb({cond(0), rseq({cond(1), act(0)})}));
  RunOptions options;
  options.tick_period = 0.1;
  CHECK(run(tree, b, options).status == NodeStatus::Failure);
  ScriptedBackend settling;
  settling.conditions = b.conditions;
  options.settle_time = 0.5;
  const RunResult result = run(tree, settling, options);
  CHECK(result.status == NodeStatus::Success);
  CHECK(result.time == doctest::Approx(0.5));
  // A failure that persists after settling is final, and costs the settle time once.
  ScriptedBackend stuck;
  stuck.conditions[0] = {false};
  stuck.conditions[1] = {false};
  const RunResult failed = run(tree, stuck, options);
  CHECK(failed.status == NodeStatus::Failure);
  CHECK(failed.ticks == 2);
  CHECK(failed.time == doctest::Approx(0.5));
}

TEST_CASE("a non-positive tick period is an argument error") {
  ScriptedBackend b;
  Tree tree(seq({}));
  RunOptions options;
  options.tick_period = 0;
  CHECK_THROWS_AS(run(tree, b, options), std::invalid_argument);
}

}  // namespace
}  // namespace btgc::bt
