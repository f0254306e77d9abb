// JSON form of behavior trees: nested nodes with their BT.CPP type names.
//   {"type": "ReactiveFallback", "children": [...]}
//   {"type": "Condition", "predicate": "On", "args": ["a", "b"], "negated": false}
//   {"type": "Action", "action": "Stack", "args": ["panda", "a", "b"]}
#include <nlohmann/json.hpp>
#include <set>

#include "compiler/emit/emit.h"
#include "compiler/emit/leaf_text.h"

namespace btgc::emit {

namespace {

using JsonValue = nlohmann::ordered_json;


JsonValue nodeJson(const model::Domain& d, const model::TaskSet& set, const model::BtNode& n) {
  using Kind = model::BtNode::Kind;
  JsonValue j;
  j["type"] = kindName(n.kind);
  if (n.kind == Kind::Condition || n.kind == Kind::Action) {
    bool action = n.kind == Kind::Action;
    std::string name = "?";
    if (action && n.id < d.actions.size()) name = d.nameOf(d.actions[n.id].name);
    if (!action && n.id < d.predicates.size()) name = d.nameOf(d.predicates[n.id].name);
    j[action ? "action" : "predicate"] = name;
    JsonValue args = JsonValue::array();
    for (model::ObjectIndex o : n.args) args.push_back(objectName(d, set, o));
    j["args"] = args;
    if (!action) j["negated"] = n.negated;
    return j;
  }
  JsonValue children = JsonValue::array();
  for (const model::BtNode& c : n.children) children.push_back(nodeJson(d, set, c));
  j["children"] = children;
  return j;
}

}  // namespace

namespace {

const char* outcomeName(plan::SearchOutcome outcome) {
  switch (outcome) {
    case plan::SearchOutcome::Solved: return "solved";
    case plan::SearchOutcome::Unsolvable: return "unsolvable";
    case plan::SearchOutcome::LimitReached: return "limit-reached";
  }
  return "?";
}

}  // namespace

std::string PlanJson(const model::Domain& domain, const std::vector<plan::PlanResult>& results) {
  std::vector<model::BehaviorTree> trees;
  for (const plan::PlanResult& r : results)
    for (const plan::TaskPlan& t : r.tasks)
      if (t.tree) trees.push_back(*t.tree);
  JsonValue out = JsonValue::parse(Json(domain, trees));
  JsonValue tasks = JsonValue::array();
  for (const plan::PlanResult& r : results) {
    const model::TaskSet& set = domain.task_sets.at(r.task_set);
    for (const plan::TaskPlan& t : r.tasks) {
      JsonValue task;
      task["task_set"] = domain.nameOf(set.name);
      task["task"] = domain.nameOf(set.tasks.at(t.task).name);
      task["outcome"] = outcomeName(t.outcome);
      if (t.outcome == plan::SearchOutcome::Solved) {
        task["cost"] = t.cost;
        JsonValue steps = JsonValue::array();
        for (const plan::ActionInstance& a : t.plan) steps.push_back(actionText(domain, set, a));
        task["plan"] = steps;
      }
      task["stats"] = {{"expanded", t.stats.expanded},
                       {"generated", t.stats.generated},
                       {"pruned_mutex", t.stats.pruned_mutex},
                       {"pruned_duplicate", t.stats.pruned_duplicate},
                       {"pruned_subsumed", t.stats.pruned_subsumed}};  // no timings: output is reproducible
      if (t.context) task["context"] = JsonValue::parse(ContextJson(domain, set, *t.context));
      tasks.push_back(std::move(task));
    }
  }
  out["tasks"] = std::move(tasks);
  return out.dump(2, ' ', false, JsonValue::error_handler_t::replace) + "\n";
}

std::string Json(const model::Domain& domain, const std::vector<model::BehaviorTree>& trees) {
  std::set<std::uint32_t> sets;
  for (const model::BehaviorTree& t : trees) sets.insert(t.task_set);
  nlohmann::ordered_json out;
  out["format"] = "btgc-behavior-trees";
  out["version"] = 1;
  out["domain"] = domain.nameOf(domain.name);
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const model::BehaviorTree& t : trees) {
    const model::TaskSet& set = taskSetOf(domain, t);
    nlohmann::ordered_json tree;
    tree["id"] = treeId(domain, t, sets.size() > 1);
    tree["task_set"] = domain.nameOf(set.name);
    tree["task"] = t.task < set.tasks.size() ? domain.nameOf(set.tasks[t.task].name) : "";
    tree["root"] = nodeJson(domain, set, t.root);
    list.push_back(std::move(tree));
  }
  out["trees"] = std::move(list);
  return out.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace btgc::emit
