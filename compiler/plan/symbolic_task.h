// The symbolic layer: a task set grounded into an index-based STRIPS task (Fast Downward's model).
// Facts are numbered 0..N-1; conditions and states are sets of facts. A fact is a ground atom
// P(o1, ..., ok) or, for atoms that some precondition or goal uses negatively, the complement
// "not P(...)", which is true exactly when the atom is false. Complements make negative literals
// ordinary facts: an action that adds P deletes "not P", one that deletes P adds "not P".
//
// The planner reads only this struct, so tests and benchmarks can build tasks directly, and the
// grounding engine (issue 6) reuses it to ask "what would this model change?".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "compiler/model/domain.h"

namespace btgc::plan {

using FactId = std::uint32_t;
using GroundActionId = std::uint32_t;

struct Fact {
  model::PredicateId predicate = model::kNone;
  std::vector<model::ObjectIndex> args;
  bool negated = false;            // a complement: "not P(args)"
  FactId complement = model::kNone;  // the other polarity of the same atom, if it exists
};

// Effects follow STRIPS with PDDL's tie rule: deletes apply first, then adds, so a fact both
// added and deleted ends up true. `del` is stored without the facts in `add`.
struct GroundAction {
  model::ActionId schema = model::kNone;
  std::vector<model::ObjectIndex> args;
  double cost = 1.0;
  std::vector<FactId> pre, add, del;  // sorted, without duplicates
};

struct Goal {
  std::uint32_t task = model::kNone;  // index into TaskSet::tasks
  std::vector<FactId> facts;          // sorted; static literals compiled away
  // Goal literals over static atoms that are false initially (so the goal can never hold).
  std::vector<model::GroundLiteral> impossible;
};

struct SymbolicTask {
  std::vector<Fact> facts;
  std::vector<GroundAction> actions;
  std::vector<FactId> init;  // facts true initially, sorted (complements included)
  std::vector<Goal> goals;

  std::size_t numFacts() const { return facts.size(); }
  // "On(a, b)", "not Clear(b)" (with the task set's object names), "f3(0, 1)" without a Domain.
  std::string factName(FactId fact, const model::Domain* domain,
                       const model::TaskSet* set) const;
  std::string actionName(GroundActionId action, const model::Domain* domain,
                         const model::TaskSet* set) const;
  model::GroundLiteral literal(FactId fact) const;  // the model literal a fact stands for
};

// `facts` in the order people read them: by predicate, then arguments, positives first.
std::vector<FactId> readingOrder(const SymbolicTask& task, std::vector<FactId> facts);

// Checks the invariants the planner relies on (ids in range, lists sorted and unique, complements
// paired, del disjoint from add). Returns an empty string when the task is well-formed.
std::string validate(const SymbolicTask& task);

// Adds complement facts for `atoms` (positive facts) and rewrites init and the action effects so
// the complements stay exact. Used by the grounder and by tests that build tasks by hand.
// Returns the complement of each atom, in the order given.
std::vector<FactId> addComplements(SymbolicTask& task, const std::vector<FactId>& atoms);

}  // namespace btgc::plan
