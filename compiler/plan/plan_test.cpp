#include "compiler/plan/plan.h"

#include <doctest/doctest.h>

#include "compiler/plan/testing/benchmark_domains.h"
#include "compiler/plan/testing/domain_builder.h"

using namespace btgc;
using namespace btgc::plan;

TEST_CASE("every task of a set is planned in one call") {
  testing::DomainBuilder b("three");
  b.type("block");
  b.type("place");
  b.predicate("At", {{"x", "block"}, {"p", "place"}});
  b.action("Move", {{"x", "block"}, {"from", "place"}, {"to", "place"}}, "At(x, from)",
           "At(x, to)", "At(x, from)");
  b.taskSet("T", {{"a", "block"}, {"b", "block"}, {"p1", "place"}, {"p2", "place"}},
            "At(a, p1), At(b, p1)");
  b.task(0, "one", "At(a, p2)");
  b.task(0, "two", "At(a, p2), At(b, p2)");
  b.task(0, "none", "At(a, p1)");
  model::Domain d = b.take();
  PlanResult r = Plan(d, 0, {});
  REQUIRE(r.tasks.size() == 3);
  CHECK(r.allSolved());
  CHECK(r.tasks[0].cost == 1);
  CHECK(r.tasks[1].cost == 2);
  CHECK(r.tasks[2].plan.empty());
  for (const TaskPlan& t : r.tasks) {
    REQUIRE(t.tree.has_value());
    CHECK(t.tree->task == t.task);
    CHECK(t.tree->task_set == 0);
    CHECK_FALSE(t.context.has_value());
  }
  CHECK(r.grounding.actions == 2 * 2);  // two blocks, from and to distinct
  // Only the chosen tasks when asked.
  PlanOptions options;
  options.tasks = {1};
  PlanResult one = Plan(d, 0, options);
  REQUIRE(one.tasks.size() == 1);
  CHECK(one.tasks[0].task == 1);
}

TEST_CASE("the plan of a solved task is the sequence of actions from the initial state") {
  model::Domain d = testing::blocksFourOpTower(3);
  PlanResult r = Plan(d, 0, {});
  REQUIRE(r.allSolved());
  std::vector<std::string> steps;
  for (const ActionInstance& a : r.tasks[0].plan) {
    std::string s = d.nameOf(d.actions[a.action].name) + "(";
    for (std::size_t i = 0; i < a.args.size(); ++i)
      s += (i ? ", " : "") + d.nameOf(d.task_sets[0].objects[a.args[i]].name);
    steps.push_back(s + ")");
  }
  CHECK(steps == std::vector<std::string>{"PickUp(b2)", "Stack(b2, b3)", "PickUp(b1)",
                                          "Stack(b1, b2)"});
  CHECK(r.grounding.mutex_pairs > 0);
}

TEST_CASE("an unsolvable task carries a context and the others still plan") {
  testing::DomainBuilder b("mixed");
  b.type("t");
  b.predicate("P", {{"x", "t"}});
  b.predicate("Q", {{"x", "t"}});
  b.action("MakeP", {{"x", "t"}}, "", "P(x)", "");
  b.taskSet("T", {{"o", "t"}}, "");
  b.task(0, "fine", "P(o)");
  b.task(0, "never", "Q(o)");
  model::Domain d = b.take();
  PlanResult r = Plan(d, 0, {});
  CHECK_FALSE(r.allSolved());
  CHECK(r.tasks[0].outcome == SearchOutcome::Solved);
  CHECK(r.tasks[1].outcome == SearchOutcome::Unsolvable);
  REQUIRE(r.tasks[1].context.has_value());
  REQUIRE(r.tasks[1].context->impossible_goals.size() == 1);
  CHECK(d.toString(r.tasks[1].context->impossible_goals[0], d.task_sets[0]) == "Q(o)");
}
