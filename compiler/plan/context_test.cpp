#include <doctest/doctest.h>

#include <algorithm>

#include "compiler/plan/plan.h"
#include "compiler/plan/testing/domain_builder.h"

using namespace btgc;
using namespace btgc::plan;

namespace {

std::vector<std::string> names(const model::Domain& d, const std::vector<model::GroundLiteral>& lits) {
  std::vector<std::string> out;
  for (const auto& l : lits) out.push_back(d.toString(l, d.task_sets[0]));
  return out;
}

std::string name(const model::Domain& d, const ActionInstance& a) {
  std::string s = d.nameOf(d.actions[a.action].name) + "(";
  for (std::size_t i = 0; i < a.args.size(); ++i)
    s += (i ? ", " : "") + d.nameOf(d.task_sets[0].objects[a.args[i]].name);
  return s + ")";
}

const PlanningContext& contextOf(const PlanResult& r, std::size_t task = 0) {
  REQUIRE(r.tasks.size() > task);
  REQUIRE(r.tasks[task].context.has_value());
  return *r.tasks[task].context;
}

// Stack needs Clear(y), which nothing adds and nothing starts with (the defect of the reference
// library task2_try_10).
model::Domain stackWithoutClear() {
  testing::DomainBuilder b("blocks");
  b.type("block");
  b.predicate("On", {{"x", "block"}, {"y", "block"}});
  b.predicate("OnTable", {{"x", "block"}});
  b.predicate("Holding", {{"x", "block"}});
  b.predicate("HandEmpty", {});
  b.predicate("Clear", {{"x", "block"}});
  b.action("PickUp", {{"x", "block"}}, "OnTable(x), HandEmpty()", "Holding(x)",
           "OnTable(x), HandEmpty()");
  b.action("Stack", {{"x", "block"}, {"y", "block"}}, "Holding(x), Clear(y)",
           "On(x, y), HandEmpty()", "Holding(x)");
  b.taskSet("T", {{"a", "block"}, {"b", "block"}}, "HandEmpty(), OnTable(a), OnTable(b)");
  b.task(0, "easy", "On(a, b)");
  return b.take();
}

}  // namespace

TEST_CASE("a missing achiever is named with the actions it blocks") {
  model::Domain d = stackWithoutClear();
  PlanResult r = Plan(d, 0, {});
  CHECK(r.tasks[0].outcome == SearchOutcome::Unsolvable);
  const PlanningContext& c = contextOf(r);
  CHECK(c.stopped_by.empty());
  CHECK(names(d, c.unreachable_goals) == std::vector<std::string>{"On(a, b)"});
  // On(a, b) has no achiever left: Stack(a, b) was dropped because Clear(b) never holds.
  REQUIRE(c.missing_achievers.size() == 1);
  const MissingAchiever& m = c.missing_achievers[0];
  CHECK(d.toString(m.literal, d.task_sets[0]) == "On(a, b)");
  REQUIRE(m.blocked_achievers.size() == 1);
  CHECK(name(d, m.blocked_achievers[0].action) == "Stack(a, b)");
  CHECK(d.toString(m.blocked_achievers[0].blocking, d.task_sets[0]) == "Clear(b)");
  CHECK(c.expanded == 0);
}

TEST_CASE("the frontier shows how close the regression came") {
  // C needs B and a Key; the Key needs C first: a cycle, so C is never reachable.
  testing::DomainBuilder b("stuck");
  b.type("t");
  b.predicate("A", {{"x", "t"}});
  b.predicate("B", {{"x", "t"}});
  b.predicate("C", {{"x", "t"}});
  b.predicate("Key", {{"x", "t"}});
  b.action("MakeB", {{"x", "t"}}, "A(x)", "B(x)", "A(x)");
  b.action("MakeC", {{"x", "t"}}, "B(x), Key(x)", "C(x)", "");
  b.action("Forge", {{"x", "t"}}, "C(x)", "Key(x)", "");
  b.taskSet("T", {{"o", "t"}}, "A(o)");
  b.task(0, "g", "C(o)");
  model::Domain d = b.take();
  PlanResult r = Plan(d, 0, {});
  const PlanningContext& c = contextOf(r);
  CHECK(names(d, c.unreachable_goals) == std::vector<std::string>{"C(o)"});
  // Unreachable, but every fact has an achiever: the cause is the cycle, listed as
  // unreachable preconditions.
  CHECK(c.missing_achievers.empty());
  std::vector<std::string> pre;
  for (const auto& u : c.unreachable_preconditions)
    pre.push_back(name(d, u.action) + ": " + d.toString(u.literal, d.task_sets[0]));
  CHECK(std::find(pre.begin(), pre.end(), "MakeC(o): Key(o)") != pre.end());
}

TEST_CASE("preconditions that never hold together are named") {
  // Finish needs P and Q together, but getting Q destroys P, and nothing restores P.
  testing::DomainBuilder b("mutex");
  b.type("t");
  for (const char* p : {"G", "P", "Q"}) b.predicate(p, {{"x", "t"}});
  b.action("Finish", {{"x", "t"}}, "P(x), Q(x)", "G(x)", "");
  b.action("GetQ", {{"x", "t"}}, "P(x)", "Q(x)", "P(x)");
  b.taskSet("T", {{"o", "t"}}, "P(o)");
  b.task(0, "g", "G(o)");
  model::Domain d = b.take();
  PlanResult r = Plan(d, 0, {});
  const PlanningContext& c = contextOf(r);
  CHECK(names(d, c.unreachable_goals) == std::vector<std::string>{"G(o)"});
  CHECK(c.missing_achievers.empty());
  REQUIRE(c.conflicting_preconditions.size() == 1);
  const ConflictingPreconditions& conflict = c.conflicting_preconditions[0];
  CHECK(name(d, conflict.action) == "Finish(o)");
  CHECK(d.toString(conflict.first, d.task_sets[0]) == "P(o)");
  CHECK(d.toString(conflict.second, d.task_sets[0]) == "Q(o)");
}

TEST_CASE("an exhausted regression lists the frontier closest to the initial state") {
  // Two tokens, three slots: any two slots can be filled, never all three. Every pair of goal
  // facts is reachable, so only the search can tell.
  testing::DomainBuilder b("tokens");
  b.type("token");
  b.type("slot");
  b.predicate("Free", {{"t", "token"}});
  b.predicate("Filled", {{"s", "slot"}});
  b.action("Put", {{"t", "token"}, {"s", "slot"}}, "Free(t)", "Filled(s)", "Free(t)");
  b.taskSet("T", {{"t1", "token"}, {"t2", "token"}, {"a", "slot"}, {"b", "slot"}, {"c", "slot"}},
            "Free(t1), Free(t2)");
  b.task(0, "all", "Filled(a), Filled(b), Filled(c)");
  model::Domain d = b.take();
  PlanResult r = Plan(d, 0, {});
  REQUIRE(r.tasks[0].outcome == SearchOutcome::Unsolvable);
  const PlanningContext& c = contextOf(r);
  CHECK(c.unreachable_goals.empty());
  CHECK(c.missing_achievers.empty());
  CHECK(c.stopped_by.empty());
  CHECK(c.expanded > 1);
  REQUIRE_FALSE(c.closest.empty());
  // Best: both tokens free and one slot filled; two Puts would then finish... if a third token
  // existed. One literal is unmet.
  const FrontierCondition& best = c.closest[0];
  CHECK(best.unmet.size() == 1);
  CHECK(best.then.size() == 2);
  CHECK(best.condition.size() == 3);
  for (std::size_t i = 1; i < c.closest.size(); ++i)
    CHECK(c.closest[i - 1].unmet.size() <= c.closest[i].unmet.size());
  CHECK(c.sketch.kind == model::BtNode::Kind::ReactiveFallback);
  CHECK(c.sketch.children.size() >= 2);
}

TEST_CASE("an expansion limit is reported as the reason") {
  testing::DomainBuilder b("chain");
  b.type("t");
  b.predicate("At", {{"x", "t"}});
  b.predicate("Road", {{"x", "t"}, {"y", "t"}});
  b.action("Walk", {{"from", "t"}, {"to", "t"}}, "At(from), Road(from, to)", "At(to)", "At(from)");
  b.taskSet("T", {{"a", "t"}, {"b", "t"}, {"c", "t"}, {"d", "t"}},
            "At(a), Road(a, b), Road(b, c), Road(c, d)");
  b.task(0, "g", "At(d)");
  model::Domain chain = b.take();
  PlanOptions options;
  options.search.max_expansions = 1;
  PlanResult r = Plan(chain, 0, options);
  REQUIRE(r.tasks[0].outcome == SearchOutcome::LimitReached);
  const PlanningContext& c = contextOf(r);
  CHECK(c.stopped_by == "expansions (1)");
  REQUIRE_FALSE(c.closest.empty());
  CHECK(names(chain, c.closest[0].unmet) == std::vector<std::string>{"At(c)"});
  REQUIRE(c.closest[0].then.size() == 1);
  CHECK(name(chain, c.closest[0].then[0]) == "Walk(c, d)");
  CHECK(c.sketch.kind == model::BtNode::Kind::ReactiveFallback);
}

TEST_CASE("goal literals that never hold together are named") {
  testing::DomainBuilder b("hands");
  b.type("arm");
  b.type("block");
  b.predicate("Holding", {{"r", "arm"}, {"x", "block"}});
  b.predicate("HandEmpty", {{"r", "arm"}});
  b.action("Pick", {{"r", "arm"}, {"x", "block"}}, "HandEmpty(r)", "Holding(r, x)", "HandEmpty(r)");
  b.taskSet("T", {{"panda", "arm"}, {"a", "block"}, {"b", "block"}}, "HandEmpty(panda)");
  b.task(0, "both", "Holding(panda, a), Holding(panda, b)");
  model::Domain d = b.take();
  PlanResult r = Plan(d, 0, {});
  const PlanningContext& c = contextOf(r);
  CHECK(c.unreachable_goals.empty());
  REQUIRE(c.conflicting_goals.size() == 1);
  CHECK(d.toString(c.conflicting_goals[0].first, d.task_sets[0]) == "Holding(panda, a)");
  CHECK(d.toString(c.conflicting_goals[0].second, d.task_sets[0]) == "Holding(panda, b)");
}
