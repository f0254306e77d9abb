// High-level model proposal (Alg. 2, lines 4-6) and cross-level refinement (lines 15-17) behind
// one interface, with two backends:
// - contextual (default, offline, deterministic for a seed): models induced from execution
//   evidence, and experiments chosen by the planning contexts of the failed tasks;
// - llm: an OpenAI-compatible chat model, prompted with the task set, the current models and
//   both kinds of context; its answers are .btg action declarations checked by our front end.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "compiler/ground/completeness.h"
#include "compiler/ground/grounding_context.h"
#include "compiler/ground/refiner.h"

namespace btgc::ground {

class ModelProposer {
 public:
  virtual ~ModelProposer() = default;
  virtual std::string name() const = 0;

  // Proposes candidate models for schemas that need one (GroundingContext::propose), running
  // the trials it needs for evidence (GroundingContext::run). `check` is the last planning
  // attempt, whose failed tasks carry the planning contexts; null before the first plan and in
  // the ablation without planning contexts. Returns how many new candidates.
  virtual std::size_t propose(GroundingContext& ctx, const PlanCheck* check) = 0;

  // A repaired model for one whose verification failed, with the evidence for each change.
  virtual RefinementProposal refine(GroundingContext& ctx, std::uint32_t schema,
                                    const ActionModel& model,
                                    const VerificationOutcome& outcome) = 0;
};

std::unique_ptr<ModelProposer> makeContextualProposer();

}  // namespace btgc::ground
