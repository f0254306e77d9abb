// The planning context of a failed search: why the goal cannot be reached, in the terms a model
// proposer can act on (which literal nothing adds, which precondition never holds, how close the
// regression came to the initial state).
#include <algorithm>
#include <set>

#include "compiler/plan/plan.h"

namespace btgc::plan {

namespace {

// Lists stay short enough to read and to put into a prompt.
constexpr std::size_t kMaxListed = 20;

ActionInstance instanceOf(const GroundAction& action) { return {action.schema, action.args}; }

bool sameAtom(const model::GroundLiteral& a, const model::GroundLiteral& b) {
  return a.predicate == b.predicate && a.args == b.args;
}

// Walks back from relaxed-unreachable facts to their causes: facts with no achiever at all
// (missing achievers), and the unreachable preconditions of the achievers in between.
class UnreachabilityExplainer {
 public:
  UnreachabilityExplainer(const GroundingResult& grounding, const TaskAnalysis& analysis,
                          PlanningContext& context)
      : g_(grounding), task_(grounding.task), analysis_(analysis), context_(context),
        achievers_(task_.numFacts()), visited_(task_.numFacts(), false) {
    for (GroundActionId a = 0; a < task_.actions.size(); ++a)
      for (FactId f : task_.actions[a].add) achievers_[f].push_back(a);
  }

  // `needed_by`: the action whose precondition `fact` is, or kNone for a goal or frontier fact.
  void explain(FactId fact, GroundActionId needed_by) {
    if (analysis_.reachable(fact)) return;
    if (achievers_[fact].empty()) noteMissing(fact, needed_by);
    if (visited_[fact]) return;
    visited_[fact] = true;
    for (GroundActionId a : achievers_[fact]) {
      bool all_reachable = true;
      for (FactId q : task_.actions[a].pre) {
        if (analysis_.reachable(q)) continue;
        all_reachable = false;
        if (context_.unreachable_preconditions.size() < kMaxListed)
          context_.unreachable_preconditions.push_back(
              {instanceOf(task_.actions[a]), task_.literal(q)});
        explain(q, a);
      }
      if (all_reachable) noteConflict(a);
    }
  }

 private:
  // An achiever whose preconditions are reachable one by one: some pair is mutex.
  void noteConflict(GroundActionId a) {
    const std::vector<FactId>& pre = task_.actions[a].pre;
    for (std::size_t i = 0; i < pre.size(); ++i)
      for (std::size_t j = i + 1; j < pre.size(); ++j)
        if (analysis_.mutex(pre[i], pre[j])) {
          if (context_.conflicting_preconditions.size() < kMaxListed)
            context_.conflicting_preconditions.push_back(
                {instanceOf(task_.actions[a]), task_.literal(pre[i]), task_.literal(pre[j])});
          return;
        }
  }

  void noteMissing(FactId fact, GroundActionId needed_by) {
    model::GroundLiteral literal = task_.literal(fact);
    auto& list = context_.missing_achievers;
    auto it = std::find_if(list.begin(), list.end(), [&](const MissingAchiever& m) {
      return sameAtom(m.literal, literal) && m.literal.negated == literal.negated;
    });
    if (it == list.end()) {
      if (list.size() >= kMaxListed) return;
      MissingAchiever missing;
      missing.literal = literal;
      if (!literal.negated)
        for (const DroppedAction& d : g_.dropped) {
          if (missing.blocked_achievers.size() >= kMaxListed) break;
          for (const model::GroundLiteral& add : d.adds)
            if (sameAtom(add, literal)) {
              missing.blocked_achievers.push_back({{d.schema, d.args}, d.blocking});
              break;
            }
        }
      list.push_back(std::move(missing));
      it = list.end() - 1;
    }
    if (needed_by != model::kNone && it->needed_by.size() < kMaxListed) {
      ActionInstance user = instanceOf(task_.actions[needed_by]);
      bool known = std::any_of(it->needed_by.begin(), it->needed_by.end(), [&](const ActionInstance& u) {
        return u.action == user.action && u.args == user.args;
      });
      if (!known) it->needed_by.push_back(std::move(user));
    }
  }

  const GroundingResult& g_;
  const SymbolicTask& task_;
  const TaskAnalysis& analysis_;
  PlanningContext& context_;
  std::vector<std::vector<GroundActionId>> achievers_;
  std::vector<bool> visited_;
};

}  // namespace

PlanningContext BuildContext(const GroundingResult& grounding, const TaskAnalysis& analysis,
                             const Goal& goal, const SearchResult& search,
                             const TreeOptions& tree) {
  const SymbolicTask& task = grounding.task;
  PlanningContext context;
  context.expanded = search.stats.expanded;
  context.generated = search.stats.generated;
  if (search.outcome == SearchOutcome::LimitReached) context.stopped_by = search.limit;
  context.impossible_goals = goal.impossible;
  context.actions_with_holes = grounding.actions_with_holes;

  UnreachabilityExplainer explainer(grounding, analysis, context);
  for (FactId f : goal.facts)
    if (!analysis.reachable(f)) {
      context.unreachable_goals.push_back(task.literal(f));
      explainer.explain(f, model::kNone);
    }

  for (std::size_t i = 0; i < goal.facts.size(); ++i)
    for (std::size_t j = i + 1; j < goal.facts.size(); ++j) {
      FactId a = goal.facts[i], b = goal.facts[j];
      if (analysis.reachable(a) && analysis.reachable(b) && analysis.mutex(a, b) &&
          context.conflicting_goals.size() < kMaxListed)
        context.conflicting_goals.push_back({task.literal(a), task.literal(b)});
    }

  std::vector<bool> in_init(task.numFacts(), false);
  for (FactId f : task.init) in_init[f] = true;
  for (std::uint32_t node : search.closest) {
    FrontierCondition frontier;
    frontier.cost_to_goal = search.nodes[node].g;
    frontier.dead_end = search.nodes[node].status == SearchNode::Status::DeadEnd;
    for (FactId f : readingOrder(task, search.facts(node))) {
      frontier.condition.push_back(task.literal(f));
      if (in_init[f]) continue;
      frontier.unmet.push_back(task.literal(f));
      // The action that introduced an unreachable fact into this condition needs it.
      GroundActionId needed_by = model::kNone;
      for (std::uint32_t n = node; n != model::kNone && search.nodes[n].parent != model::kNone;
           n = search.nodes[n].parent) {
        const GroundAction& a = task.actions[search.nodes[n].action];
        if (std::binary_search(a.pre.begin(), a.pre.end(), f)) {
          needed_by = search.nodes[n].action;
          break;
        }
      }
      explainer.explain(f, needed_by);
    }
    for (std::uint32_t n = node; search.nodes[n].parent != model::kNone; n = search.nodes[n].parent)
      frontier.then.push_back(instanceOf(task.actions[search.nodes[n].action]));
    context.closest.push_back(std::move(frontier));
  }
  TreeOptions sketch_options = tree;
  sketch_options.scope = TreeScope::Path;
  context.sketch = BuildPartialTree(task, search, search.closest, sketch_options);
  return context;
}

}  // namespace btgc::plan
