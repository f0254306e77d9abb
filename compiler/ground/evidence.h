// Execution evidence: every trial the engine ran, and its lifted view for one schema — which
// literals over the schema's parameters held at the start and at the end, and which atoms on
// objects outside the binding changed (the material of stale deletes and extra parameters).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "compiler/ground/schema.h"
#include "compiler/ground/trial.h"

namespace btgc::ground {

struct TrialRecord {
  std::size_t id = 0;                        // position in the engine's trial log
  std::uint32_t schema = 0;                  // engine schema index
  std::uint32_t task_set = 0;
  std::vector<model::ObjectIndex> binding;   // one object per schema parameter
  model::PolicyId policy = model::kNone;
  std::vector<double> hyperparameters;
  std::string purpose;                       // "probe", "verify", "relax Clear(y)", ...
  std::uint64_t seed = 0;
  TrialResult result;
};

// A literal over parameters with `_` in some places, for changes on unbound objects.
using Pattern = model::Literal;

// Which sensed atoms models look at (GroundingContext::relevant): the others never count as a
// change, a stale belief or a contradiction.
using Relevance = std::function<bool(std::uint32_t task_set, const Atom& atom)>;

struct LiftedTrial {
  const TrialRecord* record = nullptr;
  // The binding the view is lifted under: the trial's own, except for parameters the policy is
  // not given (free parameters), which GroundingContext::lifted may re-bind (see there).
  std::vector<model::ObjectIndex> binding;
  std::vector<bool> start, end;          // per LiteralSpace::literals
  std::vector<Pattern> unbound_added;    // atoms made true that name an unbound object, lifted
  std::vector<Pattern> unbound_deleted;  // the same for atoms made false
  // The concrete unbound atoms, parallel to the pattern lists (for parameter extension).
  std::vector<Atom> unbound_added_atoms, unbound_deleted_atoms;

  bool ran() const { return record->result.realized && record->result.policy_succeeded; }
  bool changed() const;  // some lifted literal or unbound atom changed
  bool startHolds(std::size_t literal) const { return start[literal]; }
};

LiftedTrial lift(const model::Domain& domain, const model::ActionSchema& schema,
                 const LiteralSpace& space, const TrialRecord& record, const Relevance& relevant);
// The same under another binding of the schema's parameters (one object per parameter).
LiftedTrial lift(const model::Domain& domain, const model::ActionSchema& schema,
                 const LiteralSpace& space, const TrialRecord& record, const Relevance& relevant,
                 const std::vector<model::ObjectIndex>& binding);

// Index of a literal in the space, or nullopt.
std::optional<std::size_t> indexOf(const LiteralSpace& space, const model::Literal& literal);

// Whether the lifted start of a trial satisfies a list of literals of the space (positive and
// negated); literals outside the space (constants, unobservable predicates) are ignored.
bool satisfiesLifted(const LiteralSpace& space, const std::vector<bool>& values,
                     const std::vector<model::Literal>& literals);

}  // namespace btgc::ground
