// Cross-level refinement (Alg. 2, lines 15-17): a candidate model no policy matched is repaired
// from the execution contexts of its trials, and every change carries the evidence behind it.
//
// - Missing precondition: the start states of consistent and inconsistent trials are
//   contrasted; a literal over the parameters that held at the start of every consistent trial
//   and was false at the start of inconsistent ones is added (greedily, until no inconsistent
//   trial is left applicable). With fewer than two consistent trials, only literals the model
//   deletes without requiring, which together were false at the start of every failure, are
//   added (contrast.h).
// - Stale belief: an atom the policy makes false in most consistent trials but the model does
//   not delete is added to del, with `_` for an object the action does not bind
//   (`del: On(x, _)`).
// - Conditional effect: when no literal over the parameters separates the failures, an add
//   effect that held only where no unbound object matched a pattern over its objects (Clear(s)
//   after a pick, not where a cup stood beside x: On(_, s)) is removed (contrast.h).
// - Wrong effect: when no trial was consistent but the policy ran, add and del are corrected to
//   what the policy did consistently (an add that never became true is dropped, a change that
//   always happened is declared).
// - Infeasible: nothing explains the failures (the policy never ran through, or no literal
//   separates success from failure); the action is reported with the evidence.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "compiler/ground/verifier.h"

namespace btgc::ground {

struct RefinementProposal {
  std::optional<ActionModel> model;  // h'
  std::vector<Refinement> changes;
  bool infeasible = false;           // no refinement can help: the evidence says why
  std::string why;
};

RefinementProposal refine(const GroundingContext& ctx, std::uint32_t schema,
                          const ActionModel& model, const VerificationOutcome& outcome);

}  // namespace btgc::ground
