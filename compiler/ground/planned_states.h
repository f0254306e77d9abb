// States the verified actions lead to: where a plan's next action would start.
//
// Random scenarios rarely put an unverified action where it does anything (a pour needs the arm
// holding a full vessel with an empty cup in reach), and the trial pool only holds states trials
// happened to end in. The task sets' own plans pass through the states that matter, so the
// verified models are applied to each initial state (breadth first, a few steps deep) and the
// predicted states join the pool, marked with what the last action made true. Start selection
// (start_states.h) prefers such states for bindings that name those atoms: after Pick(milk), a
// pour of the milk. The runner realizes a predicted state like any other pool state; what the
// physics does not bear out shows in the trial's sensed start.
#pragma once

#include <cstddef>

#include "compiler/ground/grounding_context.h"

namespace btgc::ground {

struct PlannedStatesOptions {
  std::size_t depth = 3;             // actions applied to an initial state, at most
  std::size_t per_task_set = 48;     // new states per task set, at most
};

// Adds the predicted states to ctx.pool; returns how many were new.
std::size_t addPlannedStates(GroundingContext& ctx, const PlannedStatesOptions& options = {});

}  // namespace btgc::ground
