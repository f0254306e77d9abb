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

TEST_CASE("a planning run as one JSON document: trees, outcomes, plans and contexts") {
  model::Domain d = emit::testing::stackDomain();
  // A third task nothing can achieve: holding the table.
  model::Task never;
  never.name = d.symbols.intern("never");
  never.goal = {model::GroundLiteral{*d.findPredicate("Holding"), {0, 1}, false, {}}};
  d.task_sets[0].tasks.push_back(never);
  plan::PlanResult r = plan::Plan(d, 0, {});
  nlohmann::json j = nlohmann::json::parse(emit::PlanJson(d, {r}));
  CHECK(j["trees"].size() == 2);
  REQUIRE(j["tasks"].size() == 3);
  CHECK(j["tasks"][0]["outcome"] == "solved");
  CHECK(j["tasks"][0]["plan"] == nlohmann::json{"Pick(panda, a, table)", "Stack(panda, a, b)"});
  CHECK(j["tasks"][0]["cost"] == 3);
  CHECK(j["tasks"][2]["task"] == "never");
  CHECK(j["tasks"][2]["outcome"] == "unsolvable");
  CHECK(j["tasks"][2]["context"]["impossible_goals"] == nlohmann::json{"Holding(panda, table)"});
  CHECK(j["tasks"][0].count("context") == 0);
}
