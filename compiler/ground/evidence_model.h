// The model the trials of a schema with holes support, and the two ways the contextual proposer
// changes one when the refiner finds no literal: a parameter for a derived schema (extension.h)
// and narrowing to the situation most successes share. Free functions over the per-run
// GroundingContext; the proposer (contextual_proposer.cpp) decides when each is asked.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "compiler/ground/grounding_context.h"
#include "compiler/ground/refiner.h"
#include "compiler/ground/verifier.h"

namespace btgc::ground {

// The model induced from the schema's trials (induce.h), adding `required` when it can; a derived
// schema is extended by one parameter first when every effect also touches an object the policy
// is not given. Preconditions the rest of pre implies in every state seen are dropped. nullopt
// with *why when the trials support none.
std::optional<ActionModel> inducedModel(GroundingContext& ctx, std::uint32_t schema,
                                        const std::vector<model::Literal>& required,
                                        std::string* why);

// Whether the task sets' declared inits state atoms of the literal's kind.
bool declaredKind(const GroundingContext& ctx, const model::ActionSchema& decl,
                  const model::Literal& lit);

// The model without the preconditions the rest of its pre implies wherever the world was seen.
ActionModel withoutImpliedPreconditions(const GroundingContext& ctx, std::uint32_t schema,
                                        ActionModel m);

// When no literal separated success from failure: the model narrowed by the literal most
// consistent trials and no inconsistent one started with, never one the schema was relaxed from
// (SchemaState::relaxed_away); else `proposal` unchanged.
RefinementProposal narrowedToSituation(GroundingContext& ctx, std::uint32_t schema,
                                       const ActionModel& model,
                                       const VerificationOutcome& outcome,
                                       RefinementProposal proposal);

// For a derived schema: a parameter for the object a stale delete or a separating condition
// names, and the model induced (or kept) over it; else `proposal` unchanged.
RefinementProposal extendedInstead(GroundingContext& ctx, std::uint32_t schema,
                                   const ActionModel& model, const VerificationOutcome& outcome,
                                   RefinementProposal proposal);

}  // namespace btgc::ground
