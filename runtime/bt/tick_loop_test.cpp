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

TEST_CASE("a non-positive tick period is an argument error") {
  ScriptedBackend b;
  Tree tree(seq({}));
  RunOptions options;
  options.tick_period = 0;
  CHECK_THROWS_AS(run(tree, b, options), std::invalid_argument);
}

}  // namespace
}  // namespace btgc::bt
