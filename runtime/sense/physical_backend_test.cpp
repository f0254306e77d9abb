// The BT executor against the simulated Panda: conditions sensed from physics, actions running
// their policy templates. Trees are written by hand here (the planner's are used by btgc run).
#include "runtime/sense/physical_backend.h"

#include <doctest/doctest.h>

#include "runtime/bt/trace.h"
#include "runtime/sense/test_worlds.h"

namespace btgc::sense {
namespace {

using testing::Example;
using Kind = model::BtNode::Kind;

struct TreeBuilder {
  const Example& e;
  model::BtNode control(Kind kind, std::vector<model::BtNode> children) const {
    model::BtNode n;
    n.kind = kind;
    n.children = std::move(children);
    return n;
  }
  model::BtNode leaf(const std::string& text) const {
    model::BtNode n;
    const bool is_action = text.rfind("do ", 0) == 0;
    if (is_action) {
      const std::string rest = text.substr(3);
      const std::size_t open = rest.find('(');
      n.kind = Kind::Action;
      n.id = *e.domain->findAction(rest.substr(0, open));
      n.args = e.literal("On" + rest.substr(open)).args;  // reuse the argument parser
    } else {
      const model::GroundLiteral lit = e.literal(text);
      n.kind = Kind::Condition;
      n.id = lit.predicate;
      n.args = lit.args;
      n.negated = lit.negated;
    }
    return n;
  }
  // ReactiveFallback(goal, ReactiveSequence(pre..., action)): one BT-expansion step.
  model::BtNode achieve(model::BtNode goal, std::vector<model::BtNode> then) const {
    return control(Kind::ReactiveFallback,
                   {std::move(goal), control(Kind::ReactiveSequence, std::move(then))});
  }
  // On(x, y) by picking x from the table and stacking it.
  model::BtNode stack(const std::string& x, const std::string& y) const {
    return achieve(leaf("On(" + x + ", " + y + ")"),
                   {achieve(leaf("Holding(panda, " + x + ")"),
                            {leaf("HandEmpty(panda)"), leaf("On(" + x + ", table)"),
                             leaf("Clear(" + x + ")"), leaf("do Pick(panda, " + x + ", table)")}),
                    leaf("Clear(" + y + ")"), leaf("do Stack(panda, " + x + ", " + y + ")")});
  }
};

// "Pick(panda, a, table) halted", "... SUCCESS", "... FAILURE (reason)".
std::vector<std::string> executions(const PhysicalBackend& backend) {
  std::vector<std::string> out;
  for (const ExecutionRecord& r : backend.executions()) {
    if (r.status == bt::NodeStatus::Idle) {
      out.push_back(r.action + " halted");
    } else {
      out.push_back(r.action + " " + bt::statusName(r.status) +
                    (r.reason.empty() ? "" : " (" + r.reason + ")"));
    }
  }
  return out;
}

std::string describe(const PhysicalBackend& backend) {
  std::string out;
  for (const std::string& e : executions(backend)) out += e + "\n";
  return out;
}

bool sensed(const Example& e, const PredicateSensor& sensor, const sim::World& w,
            const std::string& text) {
  const model::GroundLiteral lit = e.literal(text);
  return sensor.holds(w, lit.predicate, lit.args).value_or(false);
}

TEST_CASE("a planned-shape tree stacks a on b in simulation, with On sensed from physics") {
  Example blocks("blocks.btg");
  PredicateSensor sensor(*blocks.domain, *blocks.set);
  std::unique_ptr<sim::World> world = blocks.world();
  PhysicalBackend backend(*world, sensor);
  bt::Tree tree(TreeBuilder{blocks}.stack("a", "b"), {blocks.domain.get(), blocks.set});
  bt::RunOptions options;
  options.max_time = 40;
  const bt::RunResult result = bt::run(tree, backend, options);
  INFO(describe(backend));
  CHECK(result.status == bt::NodeStatus::Success);
  // Each action is halted by its ReactiveFallback the tick its goal is sensed: Pick when the
  // grasp engages (Holding), Stack when a is released onto b (On) — BT.CPP does the same.
  CHECK(executions(backend) ==
        std::vector<std::string>{"Pick(panda, a, table) halted", "Stack(panda, a, b) halted"});
  CHECK(sensed(blocks, sensor, *world, "On(a, b)"));
  CHECK(sensed(blocks, sensor, *world, "HandEmpty(panda)"));
  CHECK(backend.unsensed().empty());
}

// The stall guard in a tree run: the limit lowered below what an ordinary grasp needs, so the
// first action stalls (runtime/trial has the real stall, the pen pressed under the banana). The
// world stops where the policy stopped, and the run ends there: no settling, no other action.
TEST_CASE("a policy run that stalls the simulation ends the tree run at once with the reason") {
  Example blocks("blocks.btg");
  PredicateSensor sensor(*blocks.domain, *blocks.set);
  std::unique_ptr<sim::World> world = blocks.world();
  PhysicalOptions physical;
  physical.arm.max_integrator_rate = 200;  // an ordinary grasp peaks near 1,000 per second
  PhysicalBackend backend(*world, sensor, physical);
  bt::Tree tree(TreeBuilder{blocks}.stack("a", "b"), {blocks.domain.get(), blocks.set});
  bt::RunOptions options;
  options.max_time = 40;
  options.settle_time = 0.5;
  const bt::RunResult result = bt::run(tree, backend, options);
  INFO(describe(backend));
  CHECK(result.status == bt::NodeStatus::Failure);
  CHECK_FALSE(result.timed_out);
  CHECK(result.fault.find("the simulation stalled") != std::string::npos);
  REQUIRE(backend.executions().size() == 1);
  CHECK(backend.executions()[0].action == "Pick(panda, a, table)");
  CHECK(backend.executions()[0].reason.find("the simulation stalled") != std::string::npos);
  // Cut within the first window (100 steps), and the run ended there.
  CHECK(result.time < 0.5);
  CHECK(world->time() == doctest::Approx(result.time).epsilon(0.02));
}

TEST_CASE("a disturbed run recovers through reactivity: a block knocked out of the hand") {
  Example blocks("blocks.btg");
  PredicateSensor sensor(*blocks.domain, *blocks.set);
  std::unique_ptr<sim::World> world = blocks.world();
  PhysicalBackend backend(*world, sensor);
  // Once Stack has run for half a second, someone takes a out of the hand and sets it back on
  // the table at another spot.
  bool done = false;
  backend.setDisturbance([&](sim::World& w, double) {
    if (done || backend.executions().empty()) return;  // Pick has not finished yet
    if (w.time() - backend.executions().back().end < 0.5) return;
    Eigen::Isometry3d spot = Eigen::Isometry3d::Identity();
    spot.translation() = Eigen::Vector3d(0.55, -0.25, 0.0205);
    w.setObjectPose(blocks.body("a"), spot);
    done = true;
  });
  bt::Tree tree(TreeBuilder{blocks}.stack("a", "b"), {blocks.domain.get(), blocks.set});
  bt::RunOptions options;
  options.max_time = 60;
  bt::CompactTrace trace;
  const bt::RunResult result = bt::run(tree, backend, options, &trace);
  INFO(describe(backend));
  CHECK(done);
  CHECK(result.status == bt::NodeStatus::Success);
  // The second Pick is the recovery: Holding(panda, a) turned false under the running Stack.
  CHECK(executions(backend) ==
        std::vector<std::string>{"Pick(panda, a, table) halted", "Stack(panda, a, b) halted",
                                 "Pick(panda, a, table) halted", "Stack(panda, a, b) halted"});
  // The first Stack stopped right after the disturbance, long before a placement could finish.
  CHECK(backend.executions()[1].end - backend.executions()[0].end < 0.7);
  CHECK(sensed(blocks, sensor, *world, "On(a, b)"));
}

TEST_CASE("an action whose policy cannot bind fails with a reason instead of crashing") {
  Example blocks("blocks.btg");
  PredicateSensor sensor(*blocks.domain, *blocks.set);
  std::unique_ptr<sim::World> world = blocks.world();
  PhysicalOptions options;
  options.policies[*blocks.domain->findAction("Pick")] = PolicyChoice{9999, {}};
  PhysicalBackend backend(*world, sensor, options);
  bt::Tree tree(TreeBuilder{blocks}.leaf("do Pick(panda, a, table)"));
  bt::RunContext run(tree, backend);
  CHECK(run.tickOnce() == bt::NodeStatus::Failure);
  REQUIRE(run.lastChanges().size() >= 1);
  CHECK(run.lastChanges()[0].to == bt::NodeStatus::Failure);
  CHECK(run.lastChanges()[0].reason == "the action has no policy template");
}

}  // namespace
}  // namespace btgc::sense
