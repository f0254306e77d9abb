#include "compiler/plan/tree_builder.h"

#include <doctest/doctest.h>

#include <functional>

#include "compiler/plan/ground.h"
#include "compiler/plan/testing/benchmark_domains.h"
#include "compiler/plan/testing/domain_builder.h"

using namespace btgc;
using namespace btgc::plan;
using Kind = model::BtNode::Kind;

namespace {

struct Built {
  model::Domain domain;
  GroundingResult grounding;
  TaskAnalysis analysis;
  SearchResult search;
};

Built solve(model::Domain d, SearchOptions options = {}) {
  Built b{std::move(d), {}, {}, {}};
  b.grounding = Ground(b.domain, 0);
  b.analysis = Analyze(b.grounding.task);
  RegressionPlanner planner(b.grounding.task, b.analysis);
  b.search = planner.search(b.grounding.task.goals[0], options);
  return b;
}

// A compact rendering for assertions: ?[...] fallback, ->[...] sequence, R for reactive.
std::string shape(const model::BtNode& n, const model::Domain& d, const model::TaskSet& set) {
  auto args = [&]() {
    std::string s = "(";
    for (std::size_t i = 0; i < n.args.size(); ++i)
      s += (i ? "," : "") + d.nameOf(set.objects[n.args[i]].name);
    return s + ")";
  };
  switch (n.kind) {
    case Kind::Condition:
      return (n.negated ? "!" : "") + d.nameOf(d.predicates[n.id].name) + args();
    case Kind::Action: return d.nameOf(d.actions[n.id].name) + args();
    default: break;
  }
  std::string head = n.kind == Kind::Sequence ? "->" : n.kind == Kind::Fallback ? "?"
                   : n.kind == Kind::ReactiveSequence ? "R->" : "R?";
  std::string s = head + "[";
  for (std::size_t i = 0; i < n.children.size(); ++i)
    s += (i ? " " : "") + shape(n.children[i], d, set);
  return s + "]";
}

model::Domain switchDomain() {
  testing::DomainBuilder b("switch");
  b.type("lamp");
  b.predicate("On", {{"l", "lamp"}});
  b.predicate("Plugged", {{"l", "lamp"}});
  b.action("Plug", {{"l", "lamp"}}, "", "Plugged(l)", "");
  b.action("Press", {{"l", "lamp"}}, "Plugged(l)", "On(l)", "");
  b.taskSet("T", {{"x", "lamp"}}, "");
  b.task(0, "light", "On(x)");
  return b.take();
}

}  // namespace

TEST_CASE("a solution path becomes nested fallbacks") {
  Built b = solve(switchDomain());
  REQUIRE(b.search.outcome == SearchOutcome::Solved);
  const model::TaskSet& set = b.domain.task_sets[0];
  TreeOptions options;
  options.scope = TreeScope::Path;
  CHECK(shape(BuildTree(b.grounding.task, b.search, options), b.domain, set) ==
        "R?[On(x) R->[R?[Plugged(x) Plug(x)] Press(x)]]");
  options.reactive = false;
  CHECK(shape(BuildTree(b.grounding.task, b.search, options), b.domain, set) ==
        "?[On(x) ->[?[Plugged(x) Plug(x)] Press(x)]]");
}

TEST_CASE("a goal that already holds is just its condition") {
  testing::DomainBuilder db("done");
  db.type("t");
  db.predicate("P", {{"x", "t"}});
  db.predicate("Q", {{"x", "t"}});
  db.action("MakeP", {{"x", "t"}}, "", "P(x)", "");
  db.action("MakeQ", {{"x", "t"}}, "", "Q(x)", "");
  db.taskSet("T", {{"o", "t"}}, "P(o), Q(o)");
  db.task(0, "g", "P(o), Q(o)");
  Built b = solve(db.take());
  CHECK(shape(BuildTree(b.grounding.task, b.search, {}), b.domain, b.domain.task_sets[0]) ==
        "->[P(o) Q(o)]");
}

TEST_CASE("the explored tree holds every expanded condition once") {
  Built b = solve(testing::blocksRandom(5, 1));
  REQUIRE(b.search.outcome == SearchOutcome::Solved);
  REQUIRE(b.search.expanded.size() > b.search.plan.size() + 1);  // it explored off the path
  TreeOptions path, explored;
  path.scope = TreeScope::Path;
  model::BtNode small = BuildTree(b.grounding.task, b.search, path);
  model::BtNode big = BuildTree(b.grounding.task, b.search, explored);
  CHECK(treeSize(big) > treeSize(small));
  // Count Fallbacks: one per included condition that has children.
  std::function<std::size_t(const model::BtNode&)> actions = [&](const model::BtNode& n) {
    std::size_t k = n.kind == Kind::Action;
    for (const auto& c : n.children) k += actions(c);
    return k;
  };
  CHECK(actions(small) == b.search.plan.size());
  CHECK(actions(big) == b.search.expanded.size() + (b.search.solution != 0) - 1);
}

TEST_CASE("sibling conditions that share facts are factored") {
  // Three ways to get G; all need Shared1 and Shared2.
  testing::DomainBuilder db("factor");
  db.type("t");
  for (const char* p : {"G", "S1", "S2", "A", "B", "C"}) db.predicate(p, {{"x", "t"}});
  db.action("ViaA", {{"x", "t"}}, "S1(x), S2(x), A(x)", "G(x)", "");
  db.action("ViaB", {{"x", "t"}}, "S1(x), S2(x), B(x)", "G(x)", "");
  db.action("ViaC", {{"x", "t"}}, "S1(x), S2(x), C(x)", "G(x)", "");
  // So that the other facts are not static (static facts are compiled away).
  db.action("GetA", {{"x", "t"}}, "", "A(x)", "");
  db.action("GetB", {{"x", "t"}}, "", "B(x)", "");
  db.action("Spoil", {{"x", "t"}}, "G(x)", "", "S1(x), S2(x), C(x)");
  db.taskSet("T", {{"o", "t"}}, "S1(o), S2(o), C(o)");
  db.task(0, "g", "G(o)");
  Built b = solve(db.take());
  REQUIRE(b.search.outcome == SearchOutcome::Solved);
  const model::TaskSet& set = b.domain.task_sets[0];
  // UCS generates all three children at cost 1 and stops when it pops the one init satisfies;
  // the explored tree has only the expanded goal plus the solution.
  std::string s = shape(BuildTree(b.grounding.task, b.search, {}), b.domain, set);
  CHECK(s == "R?[G(o) R->[S1(o) S2(o) C(o) ViaC(o)]]");
  // A sketch over every generated child shows the factoring.
  std::vector<std::uint32_t> all;
  for (std::uint32_t i = 1; i < b.search.nodes.size(); ++i) all.push_back(i);
  std::string sketch = shape(BuildPartialTree(b.grounding.task, b.search, all, {}), b.domain, set);
  CHECK(sketch == "R?[G(o) R->[S1(o) S2(o) R?[R->[A(o) ViaA(o)] R->[B(o) ViaB(o)] R->[C(o) ViaC(o)]]]]");
  TreeOptions plain;
  plain.factor_conditions = false;
  CHECK(shape(BuildPartialTree(b.grounding.task, b.search, all, plain), b.domain, set) ==
        "R?[G(o) R->[S1(o) S2(o) A(o) ViaA(o)] R->[S1(o) S2(o) B(o) ViaB(o)] R->[S1(o) S2(o) C(o) ViaC(o)]]");
}

TEST_CASE("negative facts become negated condition leaves") {
  testing::DomainBuilder db("neg");
  db.type("door");
  db.predicate("Open", {{"d", "door"}});
  db.action("Shut", {{"d", "door"}}, "Open(d)", "", "Open(d)");
  db.taskSet("T", {{"front", "door"}}, "Open(front)");
  db.task(0, "g", "not Open(front)");
  Built b = solve(db.take());
  REQUIRE(b.search.outcome == SearchOutcome::Solved);
  CHECK(shape(BuildTree(b.grounding.task, b.search, {}), b.domain, b.domain.task_sets[0]) ==
        "R?[!Open(front) R->[Open(front) Shut(front)]]");
}

TEST_CASE("tree scopes have names") {
  TreeScope s;
  CHECK(parseTreeScope("path", s));
  CHECK(s == TreeScope::Path);
  CHECK(std::string(treeScopeName(TreeScope::Explored)) == "explored");
  CHECK_FALSE(parseTreeScope("all", s));
}
