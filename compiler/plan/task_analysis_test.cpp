#include "compiler/plan/task_analysis.h"

#include <doctest/doctest.h>

#include "compiler/plan/ground.h"
#include "compiler/plan/testing/benchmark_domains.h"
#include "compiler/plan/testing/domain_builder.h"

using namespace btgc;
using namespace btgc::plan;

namespace {
FactId find(const GroundingResult& g, const model::Domain& d, const std::string& name) {
  for (FactId f = 0; f < g.task.numFacts(); ++f)
    if (g.task.factName(f, &d, &d.task_sets[0]) == name) return f;
  FAIL("no fact " << name);
  return 0;
}
}  // namespace

TEST_CASE("h2 finds the blocks-world mutexes without being told") {
  model::Domain d = testing::blocksFourOpTower(3);
  GroundingResult g = Ground(d, 0);
  TaskAnalysis a = Analyze(g.task);
  FactId holding = find(g, d, "Holding(b1)"), empty = find(g, d, "HandEmpty()");
  FactId on12 = find(g, d, "On(b1, b2)"), on13 = find(g, d, "On(b1, b3)");
  FactId clear2 = find(g, d, "Clear(b2)"), on32 = find(g, d, "On(b3, b2)");
  CHECK(a.mutex(holding, empty));
  CHECK(a.mutex(on12, on13));        // a block is on one thing at a time
  CHECK(a.mutex(on12, clear2));      // b2 is covered
  CHECK(a.mutex(on12, on32));        // one block on b2 at a time
  CHECK_FALSE(a.mutex(on12, empty));
  CHECK_FALSE(a.mutex(on12, find(g, d, "Clear(b1)")));
  CHECK(a.mutex_pairs > 0);
  // Without h2, only reachability is known.
  TaskAnalysis relaxed = Analyze(g.task, {false});
  CHECK_FALSE(relaxed.mutex(holding, empty));
  CHECK(relaxed.mutex_pairs == 0);
}

TEST_CASE("relaxed costs count actions from the initial state") {
  model::Domain d = testing::blocksFourOpTower(3);
  GroundingResult g = Ground(d, 0);
  TaskAnalysis a = Analyze(g.task);
  CHECK(a.h_max[find(g, d, "HandEmpty()")] == 0);
  CHECK(a.h_max[find(g, d, "Holding(b1)")] == 1);
  CHECK(a.h_max[find(g, d, "On(b1, b2)")] == 2);
  // h_add counts Holding(b1) (1) and Clear(b2) (0) plus the action: 2.
  CHECK(a.h_add[find(g, d, "On(b1, b2)")] == 2);
  for (GroundActionId i = 0; i < g.task.actions.size(); ++i) CHECK(a.action_reachable[i]);
}

TEST_CASE("unreachable facts are incompatible with everything") {
  testing::DomainBuilder b("u");
  b.type("t");
  b.predicate("P", {{"x", "t"}});
  b.predicate("Q", {{"x", "t"}});
  b.predicate("R", {{"x", "t"}});
  b.action("MakeQ", {{"x", "t"}}, "R(x)", "Q(x)", "");
  b.action("MakeR", {{"x", "t"}}, "Q(x)", "R(x)", "");
  b.taskSet("T", {{"o", "t"}}, "P(o)");
  b.task(0, "g", "Q(o)");
  model::Domain d = b.take();
  GroundingResult g = Ground(d, 0);
  TaskAnalysis a = Analyze(g.task);
  FactId q = find(g, d, "Q(o)");
  CHECK_FALSE(a.reachable(q));
  CHECK(a.h_add[q] == kUnreachable);
  std::vector<Word> set(a.words, 0);
  bits::set(set.data(), q);
  CHECK_FALSE(a.consistent(set.data()));
}
