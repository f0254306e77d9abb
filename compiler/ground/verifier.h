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

#include "compiler/ground/contrast.h"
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

}  // namespace btgc::ground
