#include "compiler/ground/testing/fake_trial_runner.h"

namespace btgc::ground::testing {

TrialResult FakeTrialRunner::run(const TrialRequest& request) {
  ++trials_;
  std::mt19937_64 rng(request.seed);
  TrialResult result;
  std::string problem;
  std::optional<State> start = world_.realize(request, rng, problem);
  if (!start) {
    result.problems.push_back(problem.empty() ? "no consistent arrangement" : problem);
    return result;
  }
  result.realized = true;
  result.start = *start;
  if (request.policy == model::kNone) {
    result.end = *start;
    result.policy_succeeded = true;
    return result;
  }
  FakeOutcome outcome = world_.execute(request, *start, rng);
  result.end = std::move(outcome.end);
  result.policy_succeeded = outcome.succeeded;
  result.failure_reason = std::move(outcome.failure_reason);
  result.first_false = std::move(outcome.first_false);
  result.first_true = std::move(outcome.first_true);
  result.errors.push_back({"position_error_m", outcome.error});
  result.simulated_seconds = 1.0;
  return result;
}

}  // namespace btgc::ground::testing
