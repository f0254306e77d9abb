// The llm ModelProposer: an OpenAI-compatible chat model proposes and refines action models.
//
// Prompts carry what the contextual proposer reads: the task sets (objects, initial state,
// goals), the vocabulary (predicates with their types), the current models, the planning
// contexts of the failed tasks and the execution contexts of the schema's trials. Answers are
// .btg action declarations. They go through our own front end — spliced into the input in place
// of the declarations they replace, then Check() — and an answer that does not check is sent
// back with the diagnostics, up to LlmOptions::max_retries times (the paper's syntax-error
// retries). Verification and the trials stay the engine's; a refinement the model cannot produce
// falls back to the evidence-based refiner.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "compiler/ground/proposer.h"

namespace btgc::ground {

std::unique_ptr<ModelProposer> makeLlmProposer(const LlmOptions& options);

// An answer, after our front end read it.
struct CheckedAnswer {
  std::map<std::uint32_t, ActionModel> models;  // by schema index
  std::string diagnostics;                      // empty when the answer checks
};
CheckedAnswer checkAnswer(const GroundingContext& ctx, const LlmOptions& options,
                          const std::string& answer);

// The user message asking for models of `targets`.
std::string proposalPrompt(const GroundingContext& ctx, const PlanCheck* check,
                           const std::vector<std::uint32_t>& targets);
// The user message asking to repair `model` of `schema` from its trials.
std::string refinementPrompt(const GroundingContext& ctx, std::uint32_t schema,
                             const ActionModel& model, const VerificationOutcome& outcome);
extern const char* const kLlmSystemPrompt;

}  // namespace btgc::ground
