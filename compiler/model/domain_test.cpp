#include <doctest/doctest.h>

#include "compiler/model/domain.h"
#include "compiler/model/test_domain.h"

using namespace btgc::model;

TEST_CASE("subtyping is reflexive, transitive and rooted at object") {
  Domain d = testing::makeSmallDomain();
  TypeId surface = *d.findType("surface"), movable = *d.findType("movable");
  TypeId block = *d.findType("block"), arm = *d.findType("arm");
  CHECK(d.isSubtype(block, block));
  CHECK(d.isSubtype(block, surface));
  CHECK(d.isSubtype(block, 0));
  CHECK_FALSE(d.isSubtype(surface, movable));
  CHECK_FALSE(d.isSubtype(arm, surface));
  CHECK_FALSE(d.isSubtype(kNone, 0));
}

TEST_CASE("a malformed parent cycle does not hang isSubtype") {
  Domain d = testing::makeSmallDomain();
  d.types[1].parent = 3;  // surface <- movable <- block <- surface
  CHECK_FALSE(d.isSubtype(1, 4));
}

TEST_CASE("keypoints are inherited from ancestors") {
  Domain d = testing::makeSmallDomain();
  TypeId block = *d.findType("block");
  CHECK(d.hasKeypoint(block, d.symbols.find("grasp")));
  CHECK(d.hasKeypoint(block, d.symbols.find("top")));
  CHECK_FALSE(d.hasKeypoint(*d.findType("surface"), d.symbols.find("grasp")));
  CHECK_FALSE(d.hasKeypoint(block, d.symbols.intern("handle")));
}

TEST_CASE("find* return the index of a declaration or nullopt") {
  Domain d = testing::makeSmallDomain();
  CHECK(d.findType("object") == TypeId{0});
  CHECK(d.findPredicate("Clear") == PredicateId{1});
  CHECK(d.findAction("Pick") == ActionId{0});
  CHECK(d.findPolicy("grasp") == PolicyId{0});
  CHECK(d.findTaskSet("T") == 0u);
  CHECK_FALSE(d.findPredicate("Pick"));  // names of other kinds are not predicates
  CHECK_FALSE(d.findType("never_interned"));
  CHECK(d.task_sets[0].findObject(d.symbols.find("b")) == ObjectIndex{2});
  CHECK_FALSE(d.task_sets[0].findObject(d.symbols.find("Pick")));
}

TEST_CASE("objectsOfType includes subtypes, in index order") {
  Domain d = testing::makeSmallDomain();
  const TaskSet& set = d.task_sets[0];
  CHECK(d.objectsOfType(set, *d.findType("surface")) == std::vector<ObjectIndex>{0, 1, 2});
  CHECK(d.objectsOfType(set, *d.findType("block")) == std::vector<ObjectIndex>{1, 2});
  CHECK(d.objectsOfType(set, *d.findType("arm")).empty());
}

TEST_CASE("literals render with parameter, constant and wildcard names") {
  Domain d = testing::makeSmallDomain();
  const ActionSchema& pick = d.actions[0];
  CHECK(d.toString(pick.pre.literals[0], pick) == "On(x, s)");
  CHECK(d.toString(pick.pre.literals[1], pick) == "not Clear(x)");
  CHECK(d.toString(pick.del.literals[0], pick) == "On(x, _)");
  CHECK(d.toString(pick.del.literals[1], pick) == "Clear(table)");
  const TaskSet& set = d.task_sets[0];
  CHECK(d.toString(set.init[0], set) == "On(a, table)");
  CHECK(d.toString(set.tasks[0].goal[0], set) == "On(a, b)");
}

TEST_CASE("policy arguments bind by name and need compatible types") {
  Domain d = testing::makeSmallDomain();
  const ActionSchema& pick = d.actions[0];
  PolicyTemplate grasp = d.policies[0];
  CHECK(d.policyArguments(pick, grasp) == std::vector<std::uint32_t>{0});
  grasp.params[0].name = d.symbols.intern("s");  // s: surface is not a movable
  grasp.params[0].type.object_type = *d.findType("movable");
  CHECK_FALSE(d.policyArguments(pick, grasp));
  grasp.params[0].name = d.symbols.intern("y");  // no parameter of that name
  CHECK_FALSE(d.policyArguments(pick, grasp));
}

TEST_CASE("quantities format in SI with their unit") {
  CHECK(formatQuantity(0.1, ValueKind::Length) == "0.1m");
  CHECK(formatQuantity(1.5, ValueKind::Angle) == "1.5rad");
  CHECK(formatQuantity(0.25, ValueKind::Mass) == "0.25kg");
  CHECK(formatQuantity(-2, ValueKind::Duration) == "-2s");
  CHECK(formatQuantity(-0.0, ValueKind::Scalar) == "0");
  CHECK(std::string(valueKindName(ValueKind::Point)) == "point");
}

TEST_CASE("a Domain is a value: a copy is independent of the original") {
  Domain copy;
  {
    Domain original = testing::makeSmallDomain();
    copy = original;
    original.actions.clear();
  }
  REQUIRE(copy.actions.size() == 1);
  CHECK(copy.findType("block").has_value());  // the symbol table survives its original
  CHECK(copy.nameOf(copy.actions[0].name) == "Pick");
}
