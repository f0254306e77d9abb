#include "compiler/plan/symbolic_task.h"

#include <doctest/doctest.h>

using namespace btgc;
using namespace btgc::plan;

namespace {
// Two atoms p (fact 0) and q (fact 1); action 0 adds q and deletes p.
SymbolicTask twoAtoms() {
  SymbolicTask t;
  t.facts = {Fact{0, {}, false, model::kNone}, Fact{1, {}, false, model::kNone}};
  t.actions.push_back(GroundAction{0, {}, 1.0, {0}, {1}, {0}});
  t.init = {0};
  t.goals.push_back(Goal{0, {1}, {}});
  return t;
}
}  // namespace

TEST_CASE("a hand-built task is valid") { CHECK(validate(twoAtoms()).empty()); }

TEST_CASE("validate reports broken invariants") {
  SymbolicTask t = twoAtoms();
  t.actions[0].del = {1};  // deletes what it adds
  CHECK(validate(t).find("deletes a fact it adds") != std::string::npos);
  t = twoAtoms();
  t.init = {1, 0};
  CHECK(validate(t).find("init") != std::string::npos);
  t = twoAtoms();
  t.goals[0].facts = {7};
  CHECK_FALSE(validate(t).empty());
}

TEST_CASE("complements are exact in init and in every effect") {
  SymbolicTask t = twoAtoms();
  std::vector<FactId> c = addComplements(t, {0, 1});
  REQUIRE(c.size() == 2);
  CHECK(t.facts[c[0]].negated);
  CHECK(t.facts[c[0]].complement == 0);
  CHECK(t.facts[0].complement == c[0]);
  // p holds initially, so "not p" does not; q does not, so "not q" does.
  CHECK(t.init == std::vector<FactId>{0, c[1]});
  // Adding q deletes "not q"; deleting p adds "not p".
  CHECK(t.actions[0].add == std::vector<FactId>{1, c[0]});
  CHECK(t.actions[0].del == std::vector<FactId>{0, c[1]});
  CHECK(validate(t).empty());
  // Asking again returns the same complements.
  CHECK(addComplements(t, {1}) == std::vector<FactId>{c[1]});
  CHECK(t.numFacts() == 4);
}

TEST_CASE("names without a domain use ids") {
  SymbolicTask t = twoAtoms();
  addComplements(t, {1});
  CHECK(t.factName(0, nullptr, nullptr) == "f0()");
  CHECK(t.factName(2, nullptr, nullptr) == "not f1()");
  CHECK(t.actionName(0, nullptr, nullptr) == "a0()");
  CHECK(t.literal(2).negated);
}
