// Plan phase: a checked Domain and one of its task sets -> one behavior tree per task, or, for a
// task that cannot be solved under the action models, a PlanningContext that says why.
//
// All goals of the task set are planned in one call: grounding, the h² mutexes and the relaxed
// costs are computed once (the goals share the initial state) and reused by every search.
// The symbolic layer underneath (ground.h, symbolic_task.h, task_analysis.h, search.h) is public
// too, for the grounding engine and for tests and benchmarks that build tasks directly.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "compiler/model/behavior_tree.h"
#include "compiler/model/domain.h"
#include "compiler/plan/ground.h"
#include "compiler/plan/search.h"
#include "compiler/plan/task_analysis.h"
#include "compiler/plan/tree_builder.h"

namespace btgc::plan {

struct PlanOptions {
  SearchOptions search;
  TreeOptions tree;
  AnalysisOptions analysis;
  std::vector<std::uint32_t> tasks;  // indices into TaskSet::tasks; empty: every task
};

// A ground action in model terms: Pick(panda, a, table).
struct ActionInstance {
  model::ActionId action = model::kNone;
  std::vector<model::ObjectIndex> args;
};

// ---------- the planning context (what grounding feeds its proposer; also printed for humans)

// A condition of the regression frontier: what would have to hold for the known actions to
// finish the task, and what of it the initial state lacks.
struct FrontierCondition {
  std::vector<model::GroundLiteral> condition;
  std::vector<model::GroundLiteral> unmet;   // false in the initial state
  std::vector<ActionInstance> then;          // the actions that lead from here to the goal
  double cost_to_goal = 0;
  bool dead_end = false;  // cut off: it holds a literal that can never become true
};

// An action that would add a literal the task needs but can never run: one of its preconditions
// is over an atom nothing changes and that is false initially.
struct BlockedAchiever {
  ActionInstance action;
  model::GroundLiteral blocking;
};

// A needed literal that is false initially and that no action adds.
struct MissingAchiever {
  model::GroundLiteral literal;
  std::vector<ActionInstance> needed_by;        // actions whose precondition it is (empty: goal)
  std::vector<BlockedAchiever> blocked_achievers;
};

// A precondition that no sequence of actions can make true (relaxed reachability from init).
struct UnreachablePrecondition {
  ActionInstance action;
  model::GroundLiteral literal;
};

// An action whose preconditions are each reachable but never together (an h² mutex pair).
struct ConflictingPreconditions {
  ActionInstance action;
  model::GroundLiteral first, second;
};

struct PlanningContext {
  std::size_t expanded = 0;
  std::size_t generated = 0;
  std::string stopped_by;  // empty: the search space was exhausted; else the limit that stopped it
  std::vector<model::GroundLiteral> impossible_goals;   // static and false initially
  std::vector<model::GroundLiteral> unreachable_goals;  // no action sequence makes them true
  // Pairs of goal literals that are each reachable but never hold together (h² mutexes).
  std::vector<std::pair<model::GroundLiteral, model::GroundLiteral>> conflicting_goals;
  std::vector<MissingAchiever> missing_achievers;
  std::vector<UnreachablePrecondition> unreachable_preconditions;
  std::vector<ConflictingPreconditions> conflicting_preconditions;
  std::vector<FrontierCondition> closest;               // fewest unmet literals first
  std::vector<model::ActionId> actions_with_holes;      // not plannable until filled
  model::BtNode sketch;  // the partial tree towards the closest conditions
};

// ---------- results

struct TaskPlan {
  std::uint32_t task = model::kNone;  // index into TaskSet::tasks
  SearchOutcome outcome = SearchOutcome::Unsolvable;
  std::optional<model::BehaviorTree> tree;     // when solved
  std::vector<ActionInstance> plan;            // the action sequence from the initial state
  double cost = 0;
  SearchStatistics stats;
  std::optional<PlanningContext> context;      // when not solved
};

struct GroundingSummary {
  std::size_t facts = 0;
  std::size_t actions = 0;
  std::size_t static_atoms = 0;
  std::size_t dropped_actions = 0;
  std::size_t mutex_pairs = 0;
  std::vector<model::ActionId> actions_with_holes;
  double seconds = 0;  // grounding and analysis
};

struct PlanResult {
  std::uint32_t task_set = model::kNone;
  std::vector<TaskPlan> tasks;
  GroundingSummary grounding;

  bool allSolved() const {
    for (const TaskPlan& t : tasks)
      if (t.outcome != SearchOutcome::Solved) return false;
    return true;
  }
};

PlanResult Plan(const model::Domain& domain, std::uint32_t task_set, const PlanOptions& options);

// The context of a failed search (used by Plan; public for the grounding engine, which plans
// grounded tasks of its own).
PlanningContext BuildContext(const GroundingResult& grounding, const TaskAnalysis& analysis,
                             const Goal& goal, const SearchResult& search,
                             const TreeOptions& tree);

}  // namespace btgc::plan
