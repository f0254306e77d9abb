// One trial of a policy: set a world up in a symbolic start state, run a policy template with
// bound objects and hyperparameters, sense what holds at the end. The grounding engine learns
// and verifies action models from nothing else, so it stays free of physics: runtime/trial has
// the Simbody-backed runner, compiler/ground/testing a symbolic fake for unit tests.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "compiler/ground/state.h"
#include "compiler/model/domain.h"

namespace btgc::ground {

struct TrialRequest {
  std::uint32_t task_set = 0;                   // index into Domain::task_sets
  // What is being tested, for logs and traces: "Stack(panda, a, b)", and the model's text.
  std::string action;
  std::string model;
  // The policy template to run and its object arguments (task-set objects, one per template
  // parameter). model::kNone: no policy, only set the start up and sense it.
  model::PolicyId policy = model::kNone;
  std::vector<model::ObjectIndex> objects;
  std::vector<double> hyperparameters;          // SI, one per template hyperparameter
  // The start state: each literal must hold (a negated one must not). With randomize_others the
  // runner chooses every other atom at random among physically consistent arrangements (so a
  // missing precondition can show up); without, the start is exactly the positive literals.
  std::vector<model::GroundLiteral> start;
  bool randomize_others = true;
  // Without randomize_others: the predicates whose atoms not listed in `start` must be false.
  // Atoms of other predicates stay as the scene has them (a task set's declared init says
  // nothing about, say, InReach, and must not move objects out of reach).
  std::vector<model::PredicateId> closed;
  std::uint64_t seed = 0;                       // every random choice of the trial
};

// The execution context of one trial (the paper's I_e, minus images).
struct TrialResult {
  bool realized = false;                  // the start could be set up as requested
  std::vector<std::string> problems;      // why not, when !realized
  State start, end;                       // sensed: atoms of every sensable predicate
  bool policy_succeeded = false;          // the policy ran to its end (no primitive failed)
  std::string failure_reason;             // from the primitive that failed
  // Numeric feedback for the hyperparameter search, e.g. {"position_error_m", 0.004}: smaller is
  // better. Runners report what they measure; the sampler uses the sum. The simulation reports
  // the largest hand-to-target distance, and for a policy that failed "unfinished_fraction":
  // the part of its steps left undone (a path that left the workspace part-way counts as done
  // up to there).
  std::vector<std::pair<std::string, double>> errors;
  double simulated_seconds = 0;
  double wall_seconds = 0;
  // The physics engine's effort while the policy ran (0 for a runner without one): attempted
  // integrator steps, and the most per second of world time over a short window. Deterministic,
  // unlike wall_seconds: the measure of a trial the physics crawled through.
  long integrator_attempts = 0;
  double peak_integrator_rate = 0;
  // While the policy ran, sensed at a behavior tree's tick period (s after the policy started):
  // when each atom of the start first read false, and each atom not in the start first read
  // true. A reactive tree re-checks an action's preconditions every tick and halts it when one
  // fails before its effects hold (consistency.h). Empty when the runner does not watch.
  std::vector<std::pair<Atom, double>> first_false, first_true;
};

// Runs trials. run() is called from several threads at once, each call with its own request: an
// implementation keeps per-trial state local (its own world per call) and shares only immutable
// data. A result must depend on the request alone (the seed included), never on timing.
class TrialRunner {
 public:
  virtual ~TrialRunner() = default;
  virtual TrialResult run(const TrialRequest& request) = 0;
  // Whether the runner can sense atoms of this predicate (a predicate without a sense is
  // symbolic only: models may use it, trials cannot check it).
  virtual bool senses(model::PredicateId predicate) const = 0;
  virtual std::string name() const = 0;  // "simbody", "fake"
};

}  // namespace btgc::ground
