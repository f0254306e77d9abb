// Low-level policy sampling (Alg. 2, lines 7-14): for a candidate model h, find a policy
// template and hyperparameters whose trials, started where pre(h) holds, end consistent with h.
//
// Templates are tried in the order the action lists them. Per template, trials run in batches
// (of fixed size, so results do not depend on --jobs); the first batch uses the template's
// defaults, later ones draw from the sampler, which learns from every trial's score. Once some
// hyperparameters gave a consistent trial they become the incumbent, and further trials confirm
// them from other starts. h is verified when the incumbent is consistent in `confirmations`
// trials and in at least `min_success_rate` of its trials, and no atom the model keeps is
// systematically made false by the policy (a stale belief).
#pragma once

#include <vector>

#include "compiler/ground/consistency.h"
#include "compiler/ground/grounding_context.h"

namespace btgc::ground {

struct VerificationOutcome {
  bool verified = false;
  model::PolicyId policy = model::kNone;      // the template found, or the last one tried
  std::vector<double> hyperparameters;        // its incumbent
  std::vector<std::size_t> trials;            // ids of this verification's trials
  std::size_t applicable = 0, consistent = 0; // with the incumbent
  std::string why;                            // when not verified
};

VerificationOutcome verify(GroundingContext& ctx, std::uint32_t schema, const ActionModel& model);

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

}  // namespace btgc::ground
