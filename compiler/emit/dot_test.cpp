#include <doctest/doctest.h>

#include <algorithm>

#include "compiler/emit/emit.h"
#include "compiler/emit/test_domains.h"

using namespace btgc;

namespace {
std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}
}  // namespace

TEST_CASE("one tree is one digraph; several get a cluster each") {
  model::Domain d = emit::testing::stackDomain();
  plan::PlanOptions options;
  options.tree.scope = plan::TreeScope::Path;
  std::vector<model::BehaviorTree> trees = emit::testing::treesOf(d, options);
  std::string one = emit::Dot(d, {trees[1]});
  CHECK(one.rfind("digraph \"hold\" {\n", 0) == 0);
  CHECK(count(one, "subgraph") == 0);
  CHECK(one.find("[label=\"Pick(panda, b, table)\" shape=box style=\"rounded,filled\"") !=
        std::string::npos);
  CHECK(one.find("[label=\"not Broken(b)\" shape=ellipse]") != std::string::npos);
  CHECK(one.find("[label=\"R?\" shape=box]") != std::string::npos);
  // Every node but the root has exactly one incoming edge.
  CHECK(count(one, " [label=") == count(one, " -> ") + 1);
  std::string both = emit::Dot(d, trees);
  CHECK(count(both, "subgraph cluster_") == 2);
  CHECK(both.find("label=\"stack\";") != std::string::npos);
  CHECK(count(both, "{") == count(both, "}"));
}

TEST_CASE("quotes in labels are escaped") {
  model::Domain d = emit::testing::stackDomain();
  d.task_sets[0].objects[2].name = d.symbols.intern("a\"1");
  model::BehaviorTree tree;
  tree.task_set = 0;
  tree.task = 0;
  tree.root.kind = model::BtNode::Kind::Condition;
  tree.root.id = *d.findPredicate("Clear");
  tree.root.args = {2};
  CHECK(emit::Dot(d, {tree}).find("label=\"Clear(a\\\"1)\"") != std::string::npos);
}
