// Reading execution contexts: each trial judged against a model, and what the contrast between
// consistent and inconsistent trials says about the model (used by the verifier to tell a
// systematic failure from noise, and by the refiner to repair the model).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "compiler/ground/consistency.h"
#include "compiler/ground/grounding_context.h"

namespace btgc::ground {

// "9/9": how evidence texts count trials.
std::string fraction(std::size_t a, std::size_t b);

// Per trial of the schema, the verdict against `model` (for the refiner and the statistics).
struct JudgedTrial {
  const TrialRecord* record = nullptr;
  TrialVerdict verdict;
};
std::vector<JudgedTrial> judgeTrials(const GroundingContext& ctx, std::uint32_t schema,
                                     const ActionModel& model,
                                     const std::vector<std::size_t>& trial_ids);

// Changes the model does not declare but the policy makes in most consistent trials: atoms it
// keeps believing although they became false. Returned as patterns over the parameters
// (`_` for objects the action does not bind), each with how often it happened.
struct StaleBelief {
  model::Literal pattern;
  std::size_t deleted = 0, opportunities = 0;
  std::string example;  // "On(a, plate)"
};
std::vector<StaleBelief> staleBeliefs(const GroundingContext& ctx, std::uint32_t schema,
                                      const ActionModel& model,
                                      const std::vector<JudgedTrial>& judged);

// Add effects the policy achieves only when no object the action does not bind matches a pattern
// over the effect's objects at the start: Clear(s) after a pick holds where x stood on s alone,
// and not where a cup stood beside it (On(_, s)). A STRIPS model cannot say "unless something
// else is there", so the safe model does not promise the effect. Judged over all the schema's
// trials that ran through (the effect does not depend on hyperparameters); an effect needs two
// trials that achieved it and two that did not, all separated by the pattern.
struct ConditionalEffect {
  model::Literal add;
  model::Literal pattern;  // with `_` for the object the action does not bind
  std::string evidence;
};
std::vector<ConditionalEffect> conditionalEffects(const GroundingContext& ctx, std::uint32_t schema,
                                                  const ActionModel& model);

// An effect the policy has only where one of the effect's parameters is bound to a narrower type
// than declared: put_inside(r, x, c) makes In(x, c) true where c is a bin and sets x down on c
// anywhere else. The narrowest type every trial that achieved it bound, when at least two
// trials achieved it and at least four bound another type (none of which did); of several
// parameters, the one whose type achieved it most often. Over all the schema's trials that ran
// through from a start where the effect did not hold.
struct TypedEffect {
  std::uint32_t param = 0;
  model::TypeId type = model::kNone;
  std::size_t added = 0, of_type = 0, others = 0;  // achieved / bound a `type` / bound another
  std::string evidence;
};
// `min_added` lowered to 1 asks whether one more achieving trial could make it one.
std::optional<TypedEffect> typedEffect(const GroundingContext& ctx, std::uint32_t schema,
                                       const model::Literal& effect, std::size_t min_added = 2);

// Whether a reactive tree would halt the model's policy for `literal` as a precondition: in one
// of the trials it read false before the model's first effect held (IsClosed(c) for an Open,
// which the door leaves as it starts to move). No refinement adds such a literal; another
// must separate the failures (not IsOpen(c)).
bool breaksWhileRunning(const GroundingContext& ctx, const ActionModel& model,
                        const model::Literal& literal, const std::vector<const TrialRecord*>& trials);

// Literals over the parameters that held at the start of every consistent trial and were false at
// the start of inconsistent ones, chosen greedily until no inconsistent trial would still start
// where pre holds. Each comes with its evidence ("Stack(r, x, s) ended consistent in 9/9 trials
// where Clear(s) held at the start and in 0/7 where it did not"). With fewer than two consistent
// trials the only candidates are literals the model deletes without requiring which together were
// false at the start of every inconsistent trial (a hypothesis for verification to test).
// `every_failure`: only literals that together explain every inconsistent trial (for evidence
// pooled from several hyperparameter settings, where a bad setting may explain the rest).
struct PreconditionEvidence {
  model::Literal literal;
  std::string evidence;
};
std::vector<PreconditionEvidence> missingPreconditions(const GroundingContext& ctx,
                                                       std::uint32_t schema,
                                                       const ActionModel& model,
                                                       const std::vector<JudgedTrial>& judged,
                                                       bool every_failure = false);

// When no literal separates the failures from all consistent trials: one that does among the
// trials where a parameter was bound to a narrower type, the narrowest that every failure bound,
// while each trial binding another type was consistent (at least one did, and at least two of
// that type were consistent; positive literals only). Place(r, x, s) onto a carton with a cup on
// it sets x on the cup, and Clear(s) says so; onto a table with things on it, x lands on the
// table. Added to the whole model, the literal keeps the action off tables that are not clear
// until a relaxation frees the other types in a copy narrowed to theirs (contextual_relaxation).
std::vector<PreconditionEvidence> typedPreconditions(const GroundingContext& ctx,
                                                     std::uint32_t schema, const ActionModel& model,
                                                     const std::vector<JudgedTrial>& judged,
                                                     bool every_failure = false);

}  // namespace btgc::ground
