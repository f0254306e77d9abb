#include "compiler/ground/planned_states.h"

#include <algorithm>
#include <set>

#include "compiler/ground/completeness.h"
#include "compiler/plan/ground.h"

namespace btgc::ground {

namespace {

// The initial state a task set's trials start from: as sensed when the world could set it up.
const PoolState* initialPoolState(const GroundingContext& ctx, std::uint32_t task_set) {
  for (const PoolState& p : ctx.pool)
    if (p.task_set == task_set && p.origin.rfind("init", 0) == 0) return &p;
  return nullptr;
}

struct Node {
  std::vector<plan::FactId> facts;  // sorted: the planner's view, for applicability
  State state;                      // the world's view: the sensed init with the effects applied
  std::string path;                 // the actions that led here
};

}  // namespace

std::size_t addPlannedStates(GroundingContext& ctx, const PlannedStatesOptions& options) {
  std::shared_ptr<model::Domain> domain = buildDomain(ctx, ModelSet::Verified);
  if (domain->actions.empty()) return 0;
  std::size_t added = 0;
  for (std::uint32_t t = 0; t < domain->task_sets.size() && !ctx.stopRequested(); ++t) {
    const PoolState* init = initialPoolState(ctx, t);
    if (!init) continue;
    const plan::SymbolicTask task = plan::Ground(*domain, t).task;
    const model::TaskSet& set = domain->task_sets[t];
    std::set<std::vector<plan::FactId>> seen{task.init};
    std::vector<Node> frontier{{task.init, init->state, ""}};
    std::size_t new_here = 0;
    for (std::size_t d = 0; d < options.depth && new_here < options.per_task_set; ++d) {
      std::vector<Node> next;
      for (const Node& n : frontier) {
        for (plan::GroundActionId a = 0; a < task.actions.size(); ++a) {
          if (new_here >= options.per_task_set) break;
          const plan::GroundAction& act = task.actions[a];
          if (!std::includes(n.facts.begin(), n.facts.end(), act.pre.begin(), act.pre.end())) continue;
          std::vector<plan::FactId> facts;
          std::set_difference(n.facts.begin(), n.facts.end(), act.del.begin(), act.del.end(),
                              std::back_inserter(facts));
          facts.insert(facts.end(), act.add.begin(), act.add.end());
          std::sort(facts.begin(), facts.end());
          facts.erase(std::unique(facts.begin(), facts.end()), facts.end());
          if (!seen.insert(facts).second) continue;
          Node child{std::move(facts), n.state,
                     (n.path.empty() ? "" : n.path + ", ") + task.actionName(a, domain.get(), &set)};
          std::vector<Atom> made_true;
          for (plan::FactId f : act.del)
            if (!task.facts[f].negated) child.state.erase({task.facts[f].predicate, task.facts[f].args});
          for (plan::FactId f : act.add) {
            if (task.facts[f].negated) continue;
            Atom atom{task.facts[f].predicate, task.facts[f].args};
            child.state.insert(atom);
            made_true.push_back(atom);
          }
          if (ctx.addPool(t, child.state, "after " + child.path, false, std::move(made_true),
                          true)) {
            ++added;
            ++new_here;
          }
          if (next.size() < 4 * options.per_task_set) next.push_back(std::move(child));
        }
      }
      frontier = std::move(next);
    }
  }
  return added;
}

}  // namespace btgc::ground
