// Where trials start. Two sources, both physically consistent by construction:
// - the pool: states the world has really been in (the task sets' initial states, the sensed
//   starts and ends of earlier trials), realized exactly, with a binding under which the
//   requested literals hold;
// - random scenarios: only the requested literals are fixed and the runner arranges everything
//   else at random (the paper's "sample a scenario where pre(h) holds"), which is how a missing
//   precondition shows up.
// Among candidates, starts whose lifted view (the schema's literals under the binding) has been
// tried least often come first, so successive trials cover different situations; then random
// scenarios asking for no literal a set-up already failed to arrange (GroundingContext::
// unrealized) unless some state seen agrees with it; then, when asked, bindings that spread
// over the types of the given parameters (StartQuery::balance_types); then states
// the tasks' plans pass through (PoolState::reachable, planned_states.h); then bindings that
// name what another action just made true, and among those the binding the state relates most.
#pragma once

#include <optional>
#include <random>
#include <utility>
#include <vector>

#include "compiler/ground/grounding_context.h"

namespace btgc::ground {

struct StartQuery {
  std::uint32_t schema = 0;
  std::vector<model::Literal> holds;       // lifted literals that must hold (negated: must not)
  // Per schema parameter, a fixed object or model::kNone (free); empty: all free.
  std::vector<model::ObjectIndex> partial;
  std::uint32_t task_set = model::kNone;   // kNone: any task set
  std::size_t count = 1;
  double random_fraction = 0.5;            // share of random scenarios among the starts
  // Situations another action's trial created that name the binding's objects (both arms holding
  // the bin, for a two-arm place) before the reachable ones: for a policy that has not run
  // through from any start yet, which from the initial state does nothing.
  bool created_first = false;
  // Parameters whose objects' types the starts spread over (tables and cups as the surface of a
  // place) before anything else but the situations tried: for a relaxation, whose verdict may
  // hold for one type only (splitType in contextual_relaxation.cpp needs trials of each).
  std::vector<std::uint32_t> balance_types;
  // Parameters whose objects must be of a narrower type (the tables among a place's surfaces,
  // when a relaxation held for them in too few trials to decide).
  std::vector<std::pair<std::uint32_t, model::TypeId>> param_types;
};

struct Start {
  std::uint32_t task_set = 0;
  std::vector<model::ObjectIndex> binding;
  std::vector<model::GroundLiteral> literals;
  bool randomize_others = false;
  std::string origin;
};

std::vector<Start> chooseStarts(const GroundingContext& ctx, const StartQuery& query,
                                std::mt19937_64& rng);

// Whether the literals hold in a state under a binding (negated: the atom is absent).
bool holdsUnder(const model::Domain& domain, const model::TaskSet& set, const State& state,
                const std::vector<model::Literal>& literals,
                const std::vector<model::ObjectIndex>& binding);

}  // namespace btgc::ground
