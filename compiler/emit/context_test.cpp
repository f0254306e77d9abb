#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "compiler/emit/emit.h"
#include "compiler/emit/test_domains.h"
#include "compiler/plan/testing/benchmark_domains.h"

using namespace btgc;

namespace {

// Stack needs Clear(y), which nothing adds and no block starts with.
model::Domain stackWithoutClear() {
  plan::testing::DomainBuilder b("gap");
  b.type("arm");
  b.type("block");
  b.predicate("On", {{"x", "block"}, {"y", "block"}});
  b.predicate("Holding", {{"r", "arm"}, {"x", "block"}});
  b.predicate("Clear", {{"x", "block"}});
  b.action("Pick", {{"r", "arm"}, {"x", "block"}}, "", "Holding(r, x)", "");
  b.action("Stack", {{"r", "arm"}, {"x", "block"}, {"y", "block"}}, "Holding(r, x), Clear(y)",
           "On(x, y)", "Holding(r, x)");
  b.action("Wipe", {{"x", "block"}}, "?", "Clear(x)", "");
  b.taskSet("T", {{"panda", "arm"}, {"a", "block"}, {"b", "block"}}, "");
  b.task(0, "easy", "On(a, b)");
  return b.take();
}

const plan::PlanningContext& contextOf(const plan::PlanResult& r) {
  REQUIRE(r.tasks.at(0).context.has_value());
  return *r.tasks[0].context;
}

}  // namespace

TEST_CASE("the context of a missing achiever, for humans") {
  model::Domain d = stackWithoutClear();
  plan::PlanResult r = plan::Plan(d, 0, {});
  std::string text = emit::ContextText(d, d.task_sets[0], "easy", contextOf(r));
  CHECK(text ==
        "task 'easy': no behavior tree under the action models\n"
        "  searched 0 condition(s), generated 0; the search space is exhausted\n"
        "  goal On(a, b) is unreachable: no sequence of actions achieves it\n"
        "  nothing adds On(a, b) and it is false initially\n"
        "    Stack(panda, a, b) would add it, but needs Clear(b), which never holds\n"
        "  action 'Wipe' has holes (?) and was not used: fill them (btgc ground) to plan with it\n"
        "  closest conditions to the initial state (unmet literals first):\n"
        "    1. unmet: On(a, b)\n"
        "       condition: On(a, b)\n"
        "  partial tree:\n"
        "    On(a, b)\n");
}

TEST_CASE("the context as JSON") {
  model::Domain d = stackWithoutClear();
  plan::PlanResult r = plan::Plan(d, 0, {});
  nlohmann::json j = nlohmann::json::parse(emit::ContextJson(d, d.task_sets[0], contextOf(r)));
  CHECK(j["unreachable_goals"] == nlohmann::json{"On(a, b)"});
  REQUIRE(j["missing_achievers"].size() == 1);
  CHECK(j["missing_achievers"][0]["literal"] == "On(a, b)");
  CHECK(j["missing_achievers"][0]["blocked_achievers"][0] ==
        nlohmann::json{{"action", "Stack(panda, a, b)"}, {"blocking", "Clear(b)"}});
  CHECK(j["actions_with_holes"] == nlohmann::json{"Wipe"});
  CHECK(j["stopped_by"].is_null());
  CHECK(j["closest"][0]["unmet"] == nlohmann::json{"On(a, b)"});
}

TEST_CASE("the context of an exhausted search shows the frontier and the partial tree") {
  // Two tokens, three slots: any two slots can be filled, never all three.
  plan::testing::DomainBuilder b("tokens");
  b.type("token");
  b.type("slot");
  b.predicate("Free", {{"t", "token"}});
  b.predicate("Filled", {{"s", "slot"}});
  b.action("Put", {{"t", "token"}, {"s", "slot"}}, "Free(t)", "Filled(s)", "Free(t)");
  b.taskSet("T", {{"t1", "token"}, {"t2", "token"}, {"a", "slot"}, {"b", "slot"}, {"c", "slot"}},
            "Free(t1), Free(t2)");
  b.task(0, "all", "Filled(a), Filled(b), Filled(c)");
  model::Domain d = b.take();
  plan::PlanOptions options;
  options.search.closest_kept = 1;
  plan::PlanResult r = plan::Plan(d, 0, options);
  std::string text = emit::ContextText(d, d.task_sets[0], "all", contextOf(r));
  CHECK(text.find("the search space is exhausted") != std::string::npos);
  CHECK(text.find("    1. unmet: Filled(c)\n"
                  "       condition: Free(t1), Free(t2), Filled(c)\n"
                  "       then: Put(t2, b), Put(t1, a)\n") != std::string::npos);
  CHECK(text.find("  partial tree:\n    ReactiveFallback\n") != std::string::npos);
  CHECK(text.find("Put(t1, a)\n") != std::string::npos);
}

TEST_CASE("a search stopped by a limit says which limit") {
  plan::PlanOptions options;
  options.search.max_expansions = 1;
  model::Domain d = plan::testing::blocksFourOpTower(4);
  plan::PlanResult r = plan::Plan(d, 0, options);
  std::string text = emit::ContextText(d, d.task_sets[0], "tower", contextOf(r));
  CHECK(text.find("stopped by the expansions (1) limit (raise it to search further)") !=
        std::string::npos);
}
