#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "compiler/emit/emit.h"
#include "compiler/emit/test_domains.h"

using namespace btgc;

TEST_CASE("trees as JSON keep every node, with names resolved") {
  model::Domain d = emit::testing::stackDomain();
  plan::PlanOptions options;
  options.tree.scope = plan::TreeScope::Path;
  std::vector<model::BehaviorTree> trees = emit::testing::treesOf(d, options);
  nlohmann::json j = nlohmann::json::parse(emit::Json(d, trees));
  CHECK(j["format"] == "btgc-behavior-trees");
  CHECK(j["version"] == 1);
  REQUIRE(j["trees"].size() == 2);
  const nlohmann::json& hold = j["trees"][1];
  CHECK(hold["id"] == "hold");
  CHECK(hold["task_set"] == "Stacks");
  const nlohmann::json& root = hold["root"];
  CHECK(root["type"] == "ReactiveFallback");
  const nlohmann::json& goal = root["children"][0];
  CHECK(goal["type"] == "Sequence");
  CHECK(goal["children"][1] ==
        nlohmann::json{{"type", "Condition"}, {"predicate", "Broken"}, {"args", {"b"}}, {"negated", true}});
  const nlohmann::json& pick = root["children"][1]["children"].back();
  CHECK(pick == nlohmann::json{{"type", "Action"}, {"action", "Pick"}, {"args", {"panda", "b", "table"}}});
}
