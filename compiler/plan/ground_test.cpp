#include "compiler/plan/ground.h"

#include <doctest/doctest.h>

#include <algorithm>

#include "compiler/plan/testing/domain_builder.h"

using namespace btgc;
using namespace btgc::plan;
using btgc::plan::testing::DomainBuilder;

namespace {

std::vector<std::string> actionNames(const GroundingResult& g, const model::Domain& d) {
  std::vector<std::string> names;
  for (GroundActionId a = 0; a < g.task.actions.size(); ++a)
    names.push_back(g.task.actionName(a, &d, &d.task_sets[0]));
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> factNames(const GroundingResult& g, const model::Domain& d,
                                   const std::vector<FactId>& facts) {
  std::vector<std::string> names;
  for (FactId f : facts) names.push_back(g.task.factName(f, &d, &d.task_sets[0]));
  std::sort(names.begin(), names.end());
  return names;
}

// A small pick-and-place world: blocks on places, an arm, a static reach relation.
DomainBuilder pickPlace() {
  DomainBuilder b("pp");
  b.type("arm");
  b.type("surface");
  b.type("block", "surface");
  b.predicate("On", {{"x", "block"}, {"s", "surface"}});
  b.predicate("Holding", {{"r", "arm"}, {"x", "block"}});
  b.predicate("HandEmpty", {{"r", "arm"}});
  b.predicate("Reaches", {{"r", "arm"}, {"s", "surface"}});
  b.action("Pick", {{"r", "arm"}, {"x", "block"}, {"s", "surface"}},
           "HandEmpty(r), On(x, s), Reaches(r, s)", "Holding(r, x)", "HandEmpty(r), On(x, _)");
  b.action("Place", {{"r", "arm"}, {"x", "block"}, {"s", "surface"}},
           "Holding(r, x), Reaches(r, s)", "On(x, s), HandEmpty(r)", "Holding(r, x)");
  b.taskSet("T", {{"left", "arm"}, {"right", "arm"}, {"t1", "surface"}, {"t2", "surface"},
                  {"a", "block"}},
            "HandEmpty(left), HandEmpty(right), On(a, t1), Reaches(left, t1), Reaches(right, t2)");
  b.task(0, "move", "On(a, t2)");
  return b;
}

}  // namespace

TEST_CASE("static relations filter bindings and disappear from preconditions") {
  model::Domain d = pickPlace().take();
  GroundingResult g = Ground(d, 0);
  CHECK(validate(g.task).empty());
  // Each arm reaches one surface: 2 arms x 1 surface x 1 block, for both actions.
  CHECK(actionNames(g, d) == std::vector<std::string>{
                                 "Pick(left, a, t1)", "Pick(right, a, t2)",
                                 "Place(left, a, t1)", "Place(right, a, t2)"});
  for (const GroundAction& a : g.task.actions)
    for (FactId f : a.pre) CHECK(d.nameOf(d.predicates[g.task.facts[f].predicate].name) != "Reaches");
  CHECK(g.actions_with_holes.empty());
}

TEST_CASE("a wildcard in del expands to the atoms that can hold") {
  model::Domain d = pickPlace().take();
  GroundingResult g = Ground(d, 0);
  for (const GroundAction& a : g.task.actions) {
    if (d.nameOf(d.actions[a.schema].name) != "Pick") continue;
    // On(a, _) deletes On(a, t1) and On(a, t2); On(a, a) is never mentioned, so it is left out.
    CHECK(factNames(g, d, a.del) ==
          std::vector<std::string>{"HandEmpty(" + d.nameOf(d.task_sets[0].objects[a.args[0]].name) + ")",
                                   "On(a, t1)", "On(a, t2)"});
  }
}

TEST_CASE("goals and init become facts; the goal's task index is kept") {
  model::Domain d = pickPlace().take();
  GroundingResult g = Ground(d, 0);
  REQUIRE(g.task.goals.size() == 1);
  CHECK(g.task.goals[0].task == 0);
  CHECK(factNames(g, d, g.task.goals[0].facts) == std::vector<std::string>{"On(a, t2)"});
  CHECK(factNames(g, d, g.task.init) ==
        std::vector<std::string>{"HandEmpty(left)", "HandEmpty(right)", "On(a, t1)"});
}

TEST_CASE("actions with holes are skipped and listed") {
  DomainBuilder b = pickPlace();
  b.action("Push", {{"x", "block"}}, "?", "On(x, t2)", "");
  model::Domain d = b.take();
  GroundingResult g = Ground(d, 0);
  CHECK(g.actions_with_holes == std::vector<model::ActionId>{2});
  CHECK(g.task.actions.size() == 4);
}

TEST_CASE("negative literals get complement facts") {
  DomainBuilder b("neg");
  b.type("door");
  b.predicate("Open", {{"d", "door"}});
  b.predicate("Locked", {{"d", "door"}});
  b.action("OpenDoor", {{"d", "door"}}, "not Open(d), not Locked(d)", "Open(d)", "");
  b.action("Lock", {{"d", "door"}}, "not Open(d)", "Locked(d)", "");
  b.taskSet("T", {{"front", "door"}}, "");
  b.task(0, "shut", "not Open(front), Locked(front)");
  model::Domain d = b.take();
  GroundingResult g = Ground(d, 0);
  CHECK(validate(g.task).empty());
  CHECK(factNames(g, d, g.task.goals[0].facts) ==
        std::vector<std::string>{"Locked(front)", "not Open(front)"});
  // Nothing holds initially, so both complements do.
  CHECK(factNames(g, d, g.task.init) ==
        std::vector<std::string>{"not Locked(front)", "not Open(front)"});
  for (const GroundAction& a : g.task.actions)
    if (d.nameOf(d.actions[a.schema].name) == "Lock")
      CHECK(factNames(g, d, a.del) == std::vector<std::string>{"not Locked(front)"});
}

TEST_CASE("a precondition nothing adds drops the action and says why") {
  DomainBuilder b("gap");
  b.type("block");
  b.predicate("On", {{"x", "block"}, {"y", "block"}});
  b.predicate("Clear", {{"x", "block"}});
  b.predicate("Holding", {{"x", "block"}});
  b.action("Stack", {{"x", "block"}, {"y", "block"}}, "Holding(x), Clear(y)", "On(x, y)",
           "Holding(x)");
  b.taskSet("T", {{"a", "block"}, {"b", "block"}}, "Holding(a)");
  b.task(0, "stack", "On(a, b)");
  model::Domain d = b.take();
  GroundingResult g = Ground(d, 0);
  // Clear has no initial facts and no achiever: every Stack is dropped.
  CHECK(g.task.actions.empty());
  REQUIRE(g.dropped.size() == 2);  // Stack(a, b) and Stack(b, a)
  const DroppedAction& first = g.dropped[0];
  CHECK(d.toString(first.blocking, d.task_sets[0]).rfind("Clear(", 0) == 0);
  REQUIRE(first.adds.size() == 1);
  // The goal atom is still a fact (something would add it), so the context can explain.
  CHECK(g.task.goals[0].facts.size() == 1);
  CHECK(g.task.goals[0].impossible.empty());
}

TEST_CASE("a goal over a static atom is impossible or dropped") {
  DomainBuilder b("static");
  b.type("thing");
  b.predicate("Heavy", {{"x", "thing"}});
  b.predicate("Moved", {{"x", "thing"}});
  b.action("Move", {{"x", "thing"}}, "", "Moved(x)", "");
  b.taskSet("T", {{"rock", "thing"}, {"leaf", "thing"}}, "Heavy(rock)");
  b.task(0, "ok", "Heavy(rock), Moved(leaf)");
  b.task(0, "bad", "Heavy(leaf)");
  model::Domain d = b.take();
  GroundingResult g = Ground(d, 0);
  REQUIRE(g.task.goals.size() == 2);
  CHECK(g.task.goals[0].facts.size() == 1);  // Heavy(rock) holds and never changes
  CHECK(g.task.goals[0].impossible.empty());
  REQUIRE(g.task.goals[1].impossible.size() == 1);
  CHECK(d.toString(g.task.goals[1].impossible[0], d.task_sets[0]) == "Heavy(leaf)");
  // Selecting tasks grounds only their goals.
  CHECK(Ground(d, 0, {1}).task.goals.size() == 1);
}

TEST_CASE("constants resolve by name in the task set") {
  DomainBuilder b("const");
  b.type("block");
  b.type("place");
  b.predicate("On", {{"x", "block"}, {"p", "place"}});
  b.action("ToShelf", {{"x", "block"}}, "On(x, floor)", "On(x, shelf)", "On(x, floor)");
  b.taskSet("T", {{"a", "block"}, {"floor", "place"}, {"shelf", "place"}}, "On(a, floor)");
  b.task(0, "up", "On(a, shelf)");
  model::Domain d = b.take();
  GroundingResult g = Ground(d, 0);
  REQUIRE(g.task.actions.size() == 1);
  CHECK(factNames(g, d, g.task.actions[0].add) == std::vector<std::string>{"On(a, shelf)"});
}

TEST_CASE("distinct parameters take distinct objects") {
  DomainBuilder b("distinct");
  b.type("block");
  b.predicate("On", {{"x", "block"}, {"y", "block"}});
  b.action("Stack", {{"x", "block"}, {"y", "block"}}, "", "On(x, y)", "");
  b.taskSet("T", {{"a", "block"}, {"b", "block"}, {"c", "block"}}, "");
  b.task(0, "g", "On(a, b)");
  model::Domain d = b.take();
  GroundingResult g = Ground(d, 0);
  // 3 x 2 ordered pairs, no Stack(a, a).
  CHECK(actionNames(g, d) == std::vector<std::string>{"Stack(a, b)", "Stack(a, c)", "Stack(b, a)",
                                                      "Stack(b, c)", "Stack(c, a)", "Stack(c, b)"});
}
