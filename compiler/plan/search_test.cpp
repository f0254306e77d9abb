#include "compiler/plan/search.h"

#include <doctest/doctest.h>

#include <algorithm>

#include "compiler/plan/ground.h"
#include "compiler/plan/testing/benchmark_domains.h"
#include "compiler/plan/testing/domain_builder.h"

using namespace btgc;
using namespace btgc::plan;

namespace {

// Runs `plan` from the initial state; true iff every action applies and the goal holds at the end.
bool planReachesGoal(const SymbolicTask& task, const Goal& goal,
                     const std::vector<GroundActionId>& plan) {
  FactSet state(task.numFacts(), task.init);
  for (GroundActionId a : plan) {
    const GroundAction& action = task.actions[a];
    for (FactId f : action.pre)
      if (!state.contains(f)) return false;
    for (FactId f : action.del) state.erase(f);
    for (FactId f : action.add) state.insert(f);
  }
  for (FactId f : goal.facts)
    if (!state.contains(f)) return false;
  return true;
}

struct Planned {
  GroundingResult grounding;
  TaskAnalysis analysis;
  SearchResult search;
};

Planned planWith(const model::Domain& d, SearchOptions options, AnalysisOptions analysis = {}) {
  Planned p{Ground(d, 0), {}, {}};
  p.analysis = Analyze(p.grounding.task, analysis);
  RegressionPlanner planner(p.grounding.task, p.analysis);
  p.search = planner.search(p.grounding.task.goals[0], options);
  return p;
}

}  // namespace

TEST_CASE("search modes have names") {
  SearchMode m;
  CHECK(parseSearchMode("greedy", m));
  CHECK(m == SearchMode::Greedy);
  CHECK(std::string(searchModeName(SearchMode::AStar)) == "astar");
  CHECK_FALSE(parseSearchMode("dfs", m));
}

TEST_CASE("uniform cost finds an optimal tower plan") {
  for (int n = 2; n <= 5; ++n) {
    CAPTURE(n);
    Planned p = planWith(testing::blocksFourOpTower(n), {});
    REQUIRE(p.search.outcome == SearchOutcome::Solved);
    CHECK(p.search.cost == 2 * (n - 1));
    CHECK(p.search.plan.size() == static_cast<std::size_t>(2 * (n - 1)));
    CHECK(planReachesGoal(p.grounding.task, p.grounding.task.goals[0], p.search.plan));
  }
}

TEST_CASE("A* agrees with uniform cost; greedy and weighted find valid plans") {
  model::Domain d = testing::blocksRandom(6, 3);
  SearchOptions ucs;
  Planned optimal = planWith(d, ucs);
  REQUIRE(optimal.search.outcome == SearchOutcome::Solved);
  for (SearchMode mode : {SearchMode::AStar, SearchMode::Greedy, SearchMode::Weighted}) {
    CAPTURE(searchModeName(mode));
    SearchOptions options;
    options.mode = mode;
    Planned p = planWith(d, options);
    REQUIRE(p.search.outcome == SearchOutcome::Solved);
    CHECK(planReachesGoal(p.grounding.task, p.grounding.task.goals[0], p.search.plan));
    if (mode == SearchMode::AStar) {
      CHECK(p.search.cost == optimal.search.cost);
      CHECK(p.search.stats.expanded <= optimal.search.stats.expanded);
    } else {
      CHECK(p.search.cost >= optimal.search.cost);
    }
  }
}

TEST_CASE("greedy search expands about as many conditions as the plan is long") {
  SearchOptions greedy;
  greedy.mode = SearchMode::Greedy;
  Planned p = planWith(testing::blocksFourOpTower(8), greedy);
  REQUIRE(p.search.outcome == SearchOutcome::Solved);
  CHECK(planReachesGoal(p.grounding.task, p.grounding.task.goals[0], p.search.plan));
  CHECK(p.search.stats.expanded <= 2 * p.search.plan.size());
}

TEST_CASE("mutexes prune regressed conditions that no reachable state satisfies") {
  model::Domain d = testing::blocksFourOpTower(4);
  Planned with = planWith(d, {});
  Planned without = planWith(d, {}, {false});
  REQUIRE(with.search.outcome == SearchOutcome::Solved);
  REQUIRE(without.search.outcome == SearchOutcome::Solved);
  CHECK(with.search.cost == without.search.cost);
  CHECK(with.search.stats.pruned_mutex > 0);
  CHECK(with.search.stats.expanded < without.search.stats.expanded);
}

TEST_CASE("subsumption pruning keeps the optimal cost and saves expansions") {
  model::Domain d = testing::blocksTwoOpTower(4);
  SearchOptions no_index;
  no_index.subsumption = false;
  Planned with = planWith(d, {});
  Planned without = planWith(d, no_index);
  REQUIRE(with.search.outcome == SearchOutcome::Solved);
  CHECK(with.search.cost == without.search.cost);
  CHECK(with.search.stats.pruned_subsumed > 0);
  CHECK(with.search.stats.expanded <= without.search.stats.expanded);
}

TEST_CASE("a goal that holds initially needs no expansion") {
  testing::DomainBuilder b("trivial");
  b.type("t");
  b.predicate("P", {{"x", "t"}});
  b.action("MakeP", {{"x", "t"}}, "", "P(x)", "");
  b.taskSet("T", {{"o", "t"}}, "P(o)");
  b.task(0, "g", "P(o)");
  Planned p = planWith(b.take(), {});
  CHECK(p.search.outcome == SearchOutcome::Solved);
  CHECK(p.search.plan.empty());
  CHECK(p.search.stats.expanded == 0);
}

TEST_CASE("an unsolvable goal exhausts the search and keeps the closest conditions") {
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
  Planned p = planWith(b.take(), {});
  CHECK(p.search.outcome == SearchOutcome::Unsolvable);
  REQUIRE_FALSE(p.search.closest.empty());
}

TEST_CASE("the expansion limit stops the search") {
  SearchOptions limited;
  limited.max_expansions = 3;
  Planned p = planWith(testing::blocksFourOpTower(6), limited);
  CHECK(p.search.outcome == SearchOutcome::LimitReached);
  CHECK(p.search.stats.expanded == 3);
  CHECK(p.search.limit.find("expansions") != std::string::npos);
}

TEST_CASE("action costs are respected") {
  for (double teleport : {5.0, 2.0}) {
    CAPTURE(teleport);
    testing::DomainBuilder b("costs");
    b.type("t");
    b.predicate("At", {{"x", "t"}});
    b.predicate("Road", {{"x", "t"}, {"y", "t"}});
    b.action("Walk", {{"from", "t"}, {"to", "t"}}, "At(from), Road(from, to)", "At(to)",
             "At(from)", 1);
    b.action("Teleport", {{"to", "t"}}, "", "At(to)", "At(_)", teleport);
    b.taskSet("T", {{"a", "t"}, {"b", "t"}, {"c", "t"}, {"d", "t"}},
              "At(a), Road(a, b), Road(b, c), Road(c, d)");
    b.task(0, "g", "At(d)");
    Planned p = planWith(b.take(), {});
    REQUIRE(p.search.outcome == SearchOutcome::Solved);
    CHECK(p.search.cost == std::min(3.0, teleport));
    CHECK(planReachesGoal(p.grounding.task, p.grounding.task.goals[0], p.search.plan));
  }
}
