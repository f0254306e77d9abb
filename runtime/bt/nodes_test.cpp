// Golden tick traces of each control node, against a scripted backend. A trace line is
// "tick: transitions" in compactChanges() form: resets of completed nodes to IDLE are left out,
// RUNNING -> IDLE shows as HALTED.
#include "runtime/bt/nodes.h"

#include <doctest/doctest.h>

#include "runtime/bt/test_support.h"
#include "runtime/bt/trace.h"

namespace btgc::bt {
namespace {

using namespace testing;

enum : std::uint32_t { kGoal = 0, kPre = 1, kSafe = 2 };  // predicates
enum : std::uint32_t { kWork = 0, kFix = 1 };             // actions

const NamedDomain& names() {
  static const NamedDomain d({"Goal", "Pre", "Safe"}, {"Work", "Fix"});
  return d;
}

std::string trace(const model::BtNode& root, ScriptedBackend& backend, double max_time = 1.0) {
  Tree tree(root, names().names());
  CompactTrace observer;
  RunOptions options;
  options.tick_period = 0.1;
  options.max_time = max_time;
  run(tree, backend, options, &observer);
  return observer.text();
}

TEST_CASE("RUNNING propagates from an action up through every ancestor") {
  ScriptedBackend b;
  b.conditions[kGoal] = {false};
  b.conditions[kPre] = {true};
  b.actions[kWork] = {2, NodeStatus::Success};
  // Ticks 2 and 3 change nothing: the action is still RUNNING, so is everything above it.
  CHECK(trace(fb({cond(kGoal), seq({cond(kPre), act(kWork)})}), b) ==
        "1: Fallback#0:RUNNING Goal():FAILURE Sequence#2:RUNNING Pre():SUCCESS Work():RUNNING\n"
        "2: \n"
        "3: Work():SUCCESS Sequence#2:SUCCESS Fallback#0:SUCCESS\n");
}

TEST_CASE("a Sequence resumes at its RUNNING child and does not re-check earlier ones") {
  ScriptedBackend b;
  b.conditions[kPre] = {true, false};  // Pre turns false after the first tick
  b.actions[kWork] = {2, NodeStatus::Success};
  b.actions[kFix] = {1, NodeStatus::Success};
  CHECK(trace(seq({cond(kPre), act(kWork), act(kFix)}), b) ==
        "1: Sequence#0:RUNNING Pre():SUCCESS Work():RUNNING\n"
        "2: \n"
        "3: Work():SUCCESS Fix():RUNNING\n"
        "4: Fix():SUCCESS Sequence#0:SUCCESS\n");
  CHECK(b.evaluations[kPre] == 1);
}

TEST_CASE("a ReactiveSequence re-checks every tick and halts the running action on FAILURE") {
  ScriptedBackend b;
  b.conditions[kPre] = {true, true, false};
  b.actions[kWork] = {5, NodeStatus::Success};
  CHECK(trace(rseq({cond(kPre), act(kWork)}), b) ==
        "1: ReactiveSequence#0:RUNNING Pre():SUCCESS Work():RUNNING\n"
        "2: Pre():SUCCESS\n"
        "3: Pre():FAILURE Work():HALTED ReactiveSequence#0:FAILURE\n");
  CHECK(b.log == std::vector<std::string>{"t1 start A0", "t3 halt A0"});
}

TEST_CASE("a Fallback resumes at its RUNNING child even when an earlier child would succeed") {
  ScriptedBackend b;
  b.conditions[kGoal] = {false, true};
  b.actions[kWork] = {2, NodeStatus::Success};
  CHECK(trace(fb({cond(kGoal), act(kWork)}), b) ==
        "1: Fallback#0:RUNNING Goal():FAILURE Work():RUNNING\n"
        "2: \n"
        "3: Work():SUCCESS Fallback#0:SUCCESS\n");
}

TEST_CASE("a ReactiveFallback halts the running action once an earlier child succeeds") {
  ScriptedBackend b;
  b.conditions[kGoal] = {false, true};
  b.actions[kWork] = {5, NodeStatus::Success};
  CHECK(trace(rfb({cond(kGoal), act(kWork)}), b) ==
        "1: ReactiveFallback#0:RUNNING Goal():FAILURE Work():RUNNING\n"
        "2: Goal():SUCCESS Work():HALTED ReactiveFallback#0:SUCCESS\n");
  CHECK(b.log == std::vector<std::string>{"t1 start A0", "t2 halt A0"});
}

TEST_CASE("the BT-expansion pattern: a goal reached by someone else preempts the action") {
  // ReactiveFallback(Goal, ReactiveSequence(Pre, Work)): the planner's unit of expansion.
  ScriptedBackend b;
  b.conditions[kGoal] = {false, false, true};
  b.conditions[kPre] = {true};
  b.actions[kWork] = {5, NodeStatus::Success};
  CHECK(trace(rfb({cond(kGoal), rseq({cond(kPre), act(kWork)})}), b) ==
        "1: ReactiveFallback#0:RUNNING Goal():FAILURE ReactiveSequence#2:RUNNING Pre():SUCCESS "
        "Work():RUNNING\n"
        "2: Goal():FAILURE Pre():SUCCESS\n"
        "3: Goal():SUCCESS Work():HALTED ReactiveSequence#2:HALTED ReactiveFallback#0:SUCCESS\n");
}

TEST_CASE("a ReactiveSequence with two asynchronous children restarts the first (BT.CPP v4)") {
  // BT.CPP resets every child but the RUNNING one, so the completed first action is IDLE again
  // and is started anew on the next tick, halting the second. This is why planned trees guard
  // actions with conditions instead of chaining actions in a reactive sequence.
  ScriptedBackend b;
  b.actions[kWork] = {1, NodeStatus::Success};
  b.actions[kFix] = {1, NodeStatus::Success};
  CHECK(trace(rseq({act(kWork), act(kFix)}), b, 0.3) ==
        "1: ReactiveSequence#0:RUNNING Work():RUNNING\n"
        "2: Work():SUCCESS Fix():RUNNING\n"
        "3: Work():RUNNING Fix():HALTED\n"
        "4: Work():SUCCESS Fix():RUNNING Fix():HALTED ReactiveSequence#0:HALTED\n");
}

TEST_CASE("a failing action fails its Sequence, which restarts from the first child") {
  ScriptedBackend b;
  b.actions[kWork] = {0, NodeStatus::Success};
  b.actions[kFix] = {1, NodeStatus::Failure};
  Tree tree(seq({act(kWork), act(kFix)}), names().names());
  RunContext context(tree, b);
  CHECK(context.tickOnce() == NodeStatus::Running);
  CHECK(compactChanges(tree, context.lastChanges()) ==
        "Sequence#0:RUNNING Work():SUCCESS Fix():RUNNING");
  CHECK(context.tickOnce() == NodeStatus::Failure);
  CHECK(compactChanges(tree, context.lastChanges()) == "Fix():FAILURE Sequence#0:FAILURE");
  CHECK(context.lastChanges()[0].reason == "scripted failure");
  // Every node is IDLE again, and the next tick starts from Work.
  for (NodeIndex i = 0; i < tree.size(); ++i) CHECK(context.status(i) == NodeStatus::Idle);
  CHECK(context.tickOnce() == NodeStatus::Running);
  CHECK(compactChanges(tree, context.lastChanges()) ==
        "Sequence#0:RUNNING Work():SUCCESS Fix():RUNNING");
}

TEST_CASE("negated conditions and empty control nodes") {
  ScriptedBackend b;
  b.conditions[kSafe] = {false};
  Tree tree(seq({notCond(kSafe), fb({}), rseq({})}), names().names());
  RunContext context(tree, b);
  // not Safe() holds; an empty Fallback fails, as in BT.CPP.
  CHECK(context.tickOnce() == NodeStatus::Failure);
  CHECK(compactChanges(tree, context.lastChanges()) ==
        "Sequence#0:RUNNING not Safe():SUCCESS Fallback#2:RUNNING Fallback#2:FAILURE "
        "Sequence#0:FAILURE");
  Tree empty_reactive(rseq({}), names().names());
  RunContext context2(empty_reactive, b);
  CHECK(context2.tickOnce() == NodeStatus::Success);
}

TEST_CASE("dropping a run context halts the running policy") {
  ScriptedBackend b;
  b.actions[kWork] = {5, NodeStatus::Success};
  Tree tree(seq({act(kWork)}), names().names());
  {
    RunContext context(tree, b);
    context.tickOnce();
  }
  CHECK(b.log == std::vector<std::string>{"t1 start A0", "t1 halt A0"});
}

}  // namespace
}  // namespace btgc::bt
