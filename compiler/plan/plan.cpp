#include "compiler/plan/plan.h"

#include <chrono>

namespace btgc::plan {

PlanResult Plan(const model::Domain& domain, std::uint32_t task_set, const PlanOptions& options) {
  auto start = std::chrono::steady_clock::now();
  PlanResult result;
  result.task_set = task_set;
  GroundingResult grounding = Ground(domain, task_set, options.tasks);
  TaskAnalysis analysis = Analyze(grounding.task, options.analysis);
  RegressionPlanner planner(grounding.task, analysis);

  GroundingSummary& summary = result.grounding;
  summary.facts = grounding.task.numFacts();
  summary.actions = grounding.task.actions.size();
  summary.static_atoms = grounding.static_atoms;
  summary.dropped_actions = grounding.dropped.size();
  summary.mutex_pairs = analysis.mutex_pairs;
  summary.actions_with_holes = grounding.actions_with_holes;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  for (const Goal& goal : grounding.task.goals) {
    SearchResult search = planner.search(goal, options.search);
    TaskPlan plan;
    plan.task = goal.task;
    plan.outcome = search.outcome;
    plan.stats = search.stats;
    if (search.outcome == SearchOutcome::Solved) {
      plan.cost = search.cost;
      for (GroundActionId a : search.plan)
        plan.plan.push_back({grounding.task.actions[a].schema, grounding.task.actions[a].args});
      model::BehaviorTree tree;
      tree.task_set = task_set;
      tree.task = goal.task;
      tree.root = BuildTree(grounding.task, search, options.tree);
      plan.tree = std::move(tree);
    } else {
      plan.context = BuildContext(grounding, analysis, goal, search, options.tree);
    }
    result.tasks.push_back(std::move(plan));
  }
  return result;
}

}  // namespace btgc::plan
