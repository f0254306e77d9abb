#include <doctest/doctest.h>

#include "compiler/emit/emit.h"
#include "compiler/emit/test_domains.h"

using namespace btgc;

TEST_CASE("the text form draws the tree with box characters") {
  model::Domain d = emit::testing::stackDomain();
  plan::PlanOptions options;
  options.tree.scope = plan::TreeScope::Path;
  options.tasks = {1};
  std::vector<model::BehaviorTree> trees = emit::testing::treesOf(d, options);
  CHECK(emit::Text(d, trees) ==
        "hold:\n"
        "ReactiveFallback\n"
        "├─ Sequence\n"
        "│  ├─ Holding(panda, b)\n"
        "│  └─ not Broken(b)\n"
        "└─ ReactiveSequence\n"
        "   ├─ On(b, table)\n"
        "   ├─ HandEmpty(panda)\n"
        "   ├─ Clear(b)\n"
        "   ├─ not Broken(b)\n"
        "   └─ Pick(panda, b, table)\n");
}

TEST_CASE("an empty conjunction is shown as true") {
  model::Domain d = emit::testing::stackDomain();
  model::BtNode empty;
  CHECK(emit::Text(d, d.task_sets[0], empty) == "Sequence (true)\n");
}
