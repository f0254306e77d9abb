#include <doctest/doctest.h>

#include <stdexcept>

#include "runtime/bt/bt.h"
#include "runtime/bt/test_support.h"

namespace btgc::bt {
namespace {

using namespace testing;

TEST_CASE("a Tree numbers its nodes in preorder and names leaves from the domain") {
  NamedDomain d({"On", "Clear"}, {"Pick"}, {"panda", "a", "table"});
  Tree tree(rfb({cond(0, {1, 2}), rseq({notCond(1, {1}), act(0, {0, 1, 2})})}), d.names());
  REQUIRE(tree.size() == 5);
  CHECK(tree.label(0) == "ReactiveFallback");
  CHECK(tree.label(1) == "On(a, table)");
  CHECK(tree.label(2) == "ReactiveSequence");
  CHECK(tree.label(3) == "not Clear(a)");
  CHECK(tree.label(4) == "Pick(panda, a, table)");
  CHECK(tree.parent(0) == model::kNone);
  CHECK(tree.parent(4) == 2);
  CHECK(tree.kind(4) == model::BtNode::Kind::Action);
}

TEST_CASE("leaves without a domain are named by id, and out-of-range ids do not crash") {
  NamedDomain d({"On"}, {});
  model::BtNode unknown = act(7, {3});
  CHECK(leafLabel(unknown, {}) == "action7(3)");
  CHECK(leafLabel(cond(9, {0, 1}), d.names()) == "predicate9(0, 1)");
}

TEST_CASE("a Tree survives being moved: its nodes keep pointing at its own data") {
  ScriptedBackend b;
  b.conditions[0] = {true};
  Tree moved = [] {
    Tree t(seq({cond(0, {4})}));
    return t;
  }();
  Tree other = std::move(moved);
  RunContext context(other, b);
  CHECK(context.tickOnce() == NodeStatus::Success);
  CHECK(other.data(1).args == std::vector<model::ObjectIndex>{4});
}

TEST_CASE("a leaf with children is rejected with a message") {
  model::BtNode bad = cond(0);
  bad.children.push_back(cond(1));
  CHECK_THROWS_AS(Tree(seq({bad})), std::invalid_argument);
}

}  // namespace
}  // namespace btgc::bt
