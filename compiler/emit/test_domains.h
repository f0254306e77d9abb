// Small planned domains for the emitter tests.
#pragma once

#include <doctest/doctest.h>

#include "compiler/plan/plan.h"
#include "compiler/plan/testing/domain_builder.h"

namespace btgc::emit::testing {

// One arm picks a block from a place and stacks it: Pick needs Clear(x), a negative literal
// shows up as `not Broken(x)`, Push has a hole. Tasks: "stack" and "hold".
inline model::Domain stackDomain() {
  plan::testing::DomainBuilder b("tabletop");
  b.type("arm");
  b.type("surface");
  b.type("block", "surface");
  b.predicate("On", {{"x", "block"}, {"s", "surface"}});
  b.predicate("Holding", {{"r", "arm"}, {"x", "block"}});
  b.predicate("HandEmpty", {{"r", "arm"}});
  b.predicate("Clear", {{"s", "surface"}});
  b.predicate("Broken", {{"x", "block"}});
  b.action("Pick", {{"r", "arm"}, {"x", "block"}, {"s", "surface"}},
           "HandEmpty(r), On(x, s), Clear(x), not Broken(x)", "Holding(r, x), Clear(s)",
           "HandEmpty(r), On(x, s)");
  b.action("Stack", {{"r", "arm"}, {"x", "block"}, {"y", "block"}}, "Holding(r, x), Clear(y)",
           "On(x, y), HandEmpty(r)", "Holding(r, x), Clear(y)", 2);
  b.action("Drop", {{"r", "arm"}, {"x", "block"}}, "Holding(r, x)", "Broken(x), HandEmpty(r)",
           "Holding(r, x), On(x, _)");
  b.action("Push", {{"x", "block"}}, "?", "On(x, table)", "");
  std::uint32_t set = b.taskSet("Stacks",
                                {{"panda", "arm"}, {"table", "surface"}, {"a", "block"}, {"b", "block"}},
                                "HandEmpty(panda), On(a, table), On(b, table), Clear(a), Clear(b)");
  b.task(set, "stack", "On(a, b)");
  b.task(set, "hold", "Holding(panda, b), not Broken(b)");
  return b.take();
}

inline std::vector<model::BehaviorTree> treesOf(const model::Domain& d, plan::PlanOptions options = {}) {
  plan::PlanResult r = plan::Plan(d, 0, options);
  std::vector<model::BehaviorTree> trees;
  for (const plan::TaskPlan& t : r.tasks) {
    REQUIRE(t.tree.has_value());
    trees.push_back(*t.tree);
  }
  return trees;
}

}  // namespace btgc::emit::testing
