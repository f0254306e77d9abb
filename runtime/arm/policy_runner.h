// Runs one policy template (model::PolicyTemplate) for bound objects and hyperparameter values
// in a world: the steps in order, each step's arguments evaluated when the step starts (so
// `x.grasp` is where x is now, not where it was when the policy began), each step looked up in
// the PrimitiveRegistry by its primitive's name. The template, the domain and the registry are
// immutable and shared (they must outlive the runner, which keeps references); the runner is the
// run's context (one per run, cheap to make). Runners of different worlds can run in parallel.
//
// Driving it: start(world), then after every world.advance(dt) call tick(world, dt); or let the
// runner advance the world itself with advance() / runToCompletion().
#pragma once

#include <functional>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compiler/model/domain.h"
#include "runtime/arm/arm_run_context.h"
#include "runtime/arm/keypoints.h"
#include "runtime/arm/primitive.h"

namespace btgc::arm {

struct PolicyBinding {
  std::vector<sim::BodyIndex> objects;  // one per PolicyTemplate::params, in order
  std::vector<double> hyperparameters;  // SI, one per PolicyTemplate::hyperparams; empty: defaults
};

struct StepReport {
  std::size_t index = 0;  // into PolicyTemplate::steps
  std::string call;  // the step as run: "reach(panda, above(a.grasp, approach=0.1 m), yaw=0 deg)"
  double start_time = 0;  // world time at which it started
  StepOutcome outcome;    // status, reason, TCP-to-target errors of hand motions
};

struct PolicyReport {
  StepStatus status = StepStatus::Running;
  std::string reason;                      // FAILURE: "step 2 reach(...): ..."
  std::optional<std::size_t> failed_step;  // index into steps
  std::vector<StepReport> steps;           // the steps that started, in order
  double start_time = 0, end_time = 0;     // world time
  // The integrator's effort while the policy ran: attempted steps in all, and the most per
  // second of world time over one ArmOptions::stall_window.
  long integrator_attempts = 0;
  double peak_integrator_rate = 0;
  bool stalled = false;  // failed because the integrator exceeded ArmOptions::max_integrator_rate
};

// "SUCCESS in 5.2 s" / "FAILURE at step 2 ...", then one line per step with its errors.
std::string describe(const PolicyReport& report);

class PolicyRunner {
 public:
  PolicyRunner(const model::Domain& domain, const model::Scene& scene,
               const model::PolicyTemplate& policy, PolicyBinding binding,
               const PrimitiveRegistry& registry = standardPrimitives(),
               const ArmOptions& options = {});

  StepStatus start(sim::World& world);
  StepStatus tick(sim::World& world, double dt);
  // Stops the running step (the arm holds where it is); the run ends as a FAILURE "halted".
  void halt(sim::World& world);

  // Advances the world by `duration` in control periods, ticking the policy while it runs
  // (starting it first if needed). For callers that tick slower than the control rate.
  StepStatus advance(sim::World& world, double duration);
  // Starts if needed and drives the world until the policy ends or `timeout` seconds of world
  // time pass (then it is halted and fails with a timeout reason).
  const PolicyReport& runToCompletion(sim::World& world, double timeout = 60);
  // The same, calling `observe` every `observe_period` seconds of world time while the policy
  // runs (a trial senses there what a behavior tree ticking at that rate would see).
  const PolicyReport& runToCompletion(sim::World& world, double timeout, double observe_period,
                                      const std::function<void()>& observe);

  StepStatus status() const { return report_.status; }
  bool started() const { return started_; }
  const PolicyReport& report() const { return report_; }
  const ArmOptions& options() const { return context_.options(); }

 private:
  StepStatus startStep(sim::World& world);
  StepStatus finishStep(sim::World& world, StepStatus status);
  StepStatus failStep(sim::World& world, const std::string& reason);  // the last step failed
  StepStatus fail(sim::World& world, std::string reason);
  // Updates the integrator's effort in the report; the reason when it exceeds the limit.
  std::optional<std::string> watchIntegrator(const sim::World& world);
  std::optional<Value> evaluate(const model::PolicyExpr& expr, const EvaluationContext& context,
                                std::string* error) const;
  std::string render(const model::PolicyExpr& expr, const sim::World& world) const;

  const model::Domain& domain_;
  const model::Scene& scene_;
  const model::PolicyTemplate& policy_;
  PolicyBinding binding_;
  const PrimitiveRegistry& registry_;
  ArmRunContext context_;

  bool started_ = false;
  std::size_t next_step_ = 0;
  std::unique_ptr<PrimitiveStep> step_;
  PolicyReport report_;
  long attempts_at_start_ = 0;
  double window_start_time_ = 0;
  long window_start_attempts_ = 0;
};

}  // namespace btgc::arm
