#include "compiler/emit/leaf_text.h"

#include <doctest/doctest.h>

#include "compiler/emit/emit.h"
#include "compiler/emit/test_domains.h"

using namespace btgc;

TEST_CASE("leaves, tree ids and actions read as in the source") {
  model::Domain d = emit::testing::stackDomain();
  const model::TaskSet& set = d.task_sets[0];
  model::BtNode leaf;
  leaf.kind = model::BtNode::Kind::Condition;
  leaf.id = *d.findPredicate("On");
  leaf.args = {2, 1};
  CHECK(emit::leafText(d, set, leaf) == "On(a, table)");
  leaf.negated = true;
  CHECK(emit::leafText(d, set, leaf) == "not On(a, table)");
  CHECK(emit::actionText(d, set, {*d.findAction("Stack"), {0, 2, 3}}) == "Stack(panda, a, b)");
  model::BehaviorTree tree;
  tree.task_set = 0;
  tree.task = 1;
  CHECK(emit::treeId(d, tree, false) == "hold");
  CHECK(emit::treeId(d, tree, true) == "Stacks_hold");
  CHECK(std::string(emit::kindName(model::BtNode::Kind::ReactiveFallback)) == "ReactiveFallback");
}
