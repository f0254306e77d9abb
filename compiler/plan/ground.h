// Grounding: action schemas and predicates of a Domain instantiated over one task set's typed
// objects, into the index-based SymbolicTask the planner searches.
//
// - Parameters range over Domain::objectsOfType, and distinct parameters of one action take
//   distinct objects (Stack(r, x, s) never puts x on itself; a dual-arm lift needs two arms);
//   constants are resolved by name in the task set; `_` in a del literal stands for every object
//   of the predicate parameter's type.
// - Static facts (never added or deleted) are compiled away: a precondition on a static atom is
//   dropped when it holds initially, and the action is dropped (and recorded) when it does not.
//   Static relations that have initial facts (InReach(r, s), Road(a, b)) filter the bindings
//   while they are enumerated, so they never produce the cross product.
// - Actions with a hole (`?`) in pre, add or del are not plannable: they are skipped and listed.
#pragma once

#include <cstdint>
#include <vector>

#include "compiler/model/domain.h"
#include "compiler/plan/symbolic_task.h"

namespace btgc::plan {

// A type-correct binding of a schema that can never run: one of its preconditions is over a
// static atom that does not hold initially. Kept because the planning context explains with it
// why an atom has no achiever ("Stack(panda, a, b) would add On(a, b) but needs Clear(b)").
struct DroppedAction {
  model::ActionId schema = model::kNone;
  std::vector<model::ObjectIndex> args;
  model::GroundLiteral blocking;          // the precondition that never holds
  std::vector<model::GroundLiteral> adds;  // what it would have added
};

struct GroundingResult {
  SymbolicTask task;
  std::vector<model::ActionId> actions_with_holes;  // skipped: not plannable until filled
  std::vector<DroppedAction> dropped;
  std::size_t static_atoms = 0;  // ground atoms compiled away
};

// `tasks`: indices into TaskSet::tasks whose goals to ground; empty means every task.
GroundingResult Ground(const model::Domain& domain, std::uint32_t task_set,
                       const std::vector<std::uint32_t>& tasks = {});

}  // namespace btgc::plan
