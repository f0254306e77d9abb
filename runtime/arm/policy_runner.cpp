#include "runtime/arm/policy_runner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace btgc::arm {
namespace {

std::string quantity(double value, model::ValueKind kind) {
  char buffer[64];
  switch (kind) {
    case model::ValueKind::Length: std::snprintf(buffer, sizeof buffer, "%g m", value); break;
    case model::ValueKind::Angle:
      std::snprintf(buffer, sizeof buffer, "%g deg", value * 180 / M_PI);
      break;
    case model::ValueKind::Duration: std::snprintf(buffer, sizeof buffer, "%g s", value); break;
    case model::ValueKind::Mass: std::snprintf(buffer, sizeof buffer, "%g kg", value); break;
    default: std::snprintf(buffer, sizeof buffer, "%g", value); break;
  }
  return buffer;
}

}  // namespace

PolicyRunner::PolicyRunner(const model::Domain& domain, const model::Scene& scene,
                           const model::PolicyTemplate& policy, PolicyBinding binding,
                           const PrimitiveRegistry& registry, const ArmOptions& options)
    : domain_(domain),
      scene_(scene),
      policy_(policy),
      binding_(std::move(binding)),
      registry_(registry),
      context_(options) {}

StepStatus PolicyRunner::start(sim::World& world) {
  if (started_) return report_.status;
  started_ = true;
  report_.start_time = report_.end_time = window_start_time_ = world.time();
  attempts_at_start_ = window_start_attempts_ = world.statistics().attempts;
  const std::string& name = domain_.nameOf(policy_.name);
  if (binding_.objects.size() != policy_.params.size())
    return fail(world, "policy '" + name + "' takes " + std::to_string(policy_.params.size()) +
                           " objects but " + std::to_string(binding_.objects.size()) +
                           " were bound");
  for (sim::BodyIndex body : binding_.objects)
    if (body >= world.bodyCount())
      return fail(world, "policy '" + name + "' is bound to a body the world does not have");
  if (binding_.hyperparameters.empty()) {
    for (const model::HyperParam& h : policy_.hyperparams)
      binding_.hyperparameters.push_back(h.default_value);
  }
  if (binding_.hyperparameters.size() != policy_.hyperparams.size())
    return fail(world, "policy '" + name + "' has " + std::to_string(policy_.hyperparams.size()) +
                           " hyperparameters but " +
                           std::to_string(binding_.hyperparameters.size()) + " values were given");
  report_.status = StepStatus::Running;
  return startStep(world);
}

StepStatus PolicyRunner::tick(sim::World& world, double dt) {
  if (!started_) return start(world);
  if (report_.status != StepStatus::Running) return report_.status;
  report_.end_time = world.time();
  if (std::optional<std::string> stalled = watchIntegrator(world)) {
    report_.stalled = true;
    if (step_) {
      step_->halt(world);
      report_.steps.back().outcome = step_->outcome();
      report_.steps.back().outcome.reason = *stalled;
      step_.reset();
    }
    return failStep(world, *stalled);
  }
  return finishStep(world, step_->tick(world, dt));
}

std::optional<std::string> PolicyRunner::watchIntegrator(const sim::World& world) {
  const long attempts = world.statistics().attempts;
  report_.integrator_attempts = attempts - attempts_at_start_;
  const ArmOptions& options = context_.options();
  if (options.stall_window <= 0) return std::nullopt;
  const double elapsed = world.time() - window_start_time_;
  const long in_window = attempts - window_start_attempts_;
  // Checked every tick, not only when the window closes: at a stalled rate half a second of
  // world time is minutes of wall time. Past the window's allowance the window's rate exceeds
  // the limit whatever comes next, so the cut is the same decision, made sooner.
  const double allowance = options.max_integrator_rate * options.stall_window;
  if (options.max_integrator_rate > 0 && static_cast<double>(in_window) > allowance) {
    const double rate = static_cast<double>(in_window) / std::max(elapsed, 1e-6);
    report_.peak_integrator_rate = std::max(report_.peak_integrator_rate, rate);
    char buffer[200];
    std::snprintf(buffer, sizeof buffer,
                  "the simulation stalled: %ld integrator steps in %.2f s of world time (the "
                  "limit is %.0f per second); bodies are pressed into each other",
                  in_window, elapsed, options.max_integrator_rate);
    return std::string(buffer);
  }
  if (elapsed + 1e-9 < options.stall_window) return std::nullopt;
  report_.peak_integrator_rate =
      std::max(report_.peak_integrator_rate, static_cast<double>(in_window) / elapsed);
  window_start_time_ = world.time();
  window_start_attempts_ = attempts;
  return std::nullopt;
}

void PolicyRunner::halt(sim::World& world) {
  if (report_.status != StepStatus::Running || !started_) return;
  if (step_) {
    step_->halt(world);
    report_.steps.back().outcome = step_->outcome();
    report_.steps.back().outcome.status = StepStatus::Failure;
    report_.steps.back().outcome.reason = "halted";
  }
  step_.reset();
  report_.status = StepStatus::Failure;
  report_.reason = "halted";
  report_.end_time = world.time();
}

StepStatus PolicyRunner::advance(sim::World& world, double duration) {
  if (!started_) start(world);
  const double period = context_.options().control_period;
  const int ticks = std::max(1, static_cast<int>(std::lround(duration / period)));
  const double dt = duration / ticks;
  for (int i = 0; i < ticks; ++i) {
    world.advance(dt);
    if (report_.status == StepStatus::Running) tick(world, dt);
  }
  return report_.status;
}

const PolicyReport& PolicyRunner::runToCompletion(sim::World& world, double timeout) {
  return runToCompletion(world, timeout, 0, {});
}

const PolicyReport& PolicyRunner::runToCompletion(sim::World& world, double timeout,
                                                  double observe_period,
                                                  const std::function<void()>& observe) {
  if (!started_) start(world);
  const double period = context_.options().control_period;
  const double deadline = world.time() + timeout;
  double next_observation = world.time() + observe_period;
  while (report_.status == StepStatus::Running) {
    if (world.time() >= deadline) {
      halt(world);
      char buffer[96];
      std::snprintf(buffer, sizeof buffer, "the policy did not finish within %g s", timeout);
      report_.reason = buffer;
      break;
    }
    world.advance(period);
    tick(world, period);
    if (observe && report_.status == StepStatus::Running &&
        world.time() + 1e-9 >= next_observation) {
      observe();
      next_observation += observe_period;
    }
  }
  return report_;
}

// Starts steps until one is running or the policy ends.
StepStatus PolicyRunner::startStep(sim::World& world) {
  if (next_step_ >= policy_.steps.size()) {
    report_.status = StepStatus::Success;
    report_.end_time = world.time();
    return report_.status;
  }
  const std::size_t index = next_step_++;
  const model::PolicyStep& step = policy_.steps[index];
  StepReport entry;
  entry.index = index;
  entry.start_time = world.time();
  model::PolicyExpr as_call;
  as_call.kind = model::PolicyExpr::Kind::Call;
  as_call.index = step.primitive;
  as_call.args = step.args;
  entry.call = render(as_call, world);
  report_.steps.push_back(entry);

  const std::string name = step.primitive < domain_.primitives.size()
                               ? domain_.nameOf(domain_.primitives[step.primitive].name)
                               : std::string("?");
  const PrimitiveDefinition* definition = registry_.find(name);
  if (!definition || !definition->make_step)
    return failStep(world, definition ? "'" + name + "' computes a value; it is not a step"
                                      : "the runtime has no primitive '" + name + "'");
  const EvaluationContext evaluation{world, domain_, scene_};
  std::vector<Value> args;
  std::string error;
  for (const model::PolicyExpr& arg : step.args) {
    std::optional<Value> v = evaluate(arg, evaluation, &error);
    if (!v) return failStep(world, error);
    args.push_back(std::move(*v));
  }
  step_ = definition->make_step(args, &error);
  if (!step_) return failStep(world, error);
  return finishStep(world, step_->start(world, context_));
}

StepStatus PolicyRunner::finishStep(sim::World& world, StepStatus status) {
  if (status == StepStatus::Running) return status;
  report_.steps.back().outcome = step_->outcome();
  step_.reset();
  if (status == StepStatus::Failure) return failStep(world, report_.steps.back().outcome.reason);
  return startStep(world);
}

StepStatus PolicyRunner::failStep(sim::World& world, const std::string& reason) {
  StepReport& last = report_.steps.back();
  last.outcome.status = StepStatus::Failure;
  if (last.outcome.reason.empty()) last.outcome.reason = reason;
  report_.failed_step = report_.steps.size() - 1;
  return fail(world, "step " + std::to_string(last.index + 1) + " " + last.call + ": " + reason);
}

StepStatus PolicyRunner::fail(sim::World& world, std::string reason) {
  report_.status = StepStatus::Failure;
  report_.reason = std::move(reason);
  report_.end_time = world.time();
  return report_.status;
}

std::optional<Value> PolicyRunner::evaluate(const model::PolicyExpr& expr,
                                            const EvaluationContext& context,
                                            std::string* error) const {
  using Kind = model::PolicyExpr::Kind;
  switch (expr.kind) {
    case Kind::Quantity: return Value::ofNumber(expr.value);
    case Kind::String: return Value::ofText(expr.text);
    case Kind::ObjectParam:
      if (expr.index >= binding_.objects.size()) break;
      return Value::ofBody(binding_.objects[expr.index]);
    case Kind::HyperParam:
      if (expr.index >= binding_.hyperparameters.size()) break;
      return Value::ofNumber(binding_.hyperparameters[expr.index]);
    case Kind::Keypoint: {
      if (expr.index >= binding_.objects.size()) break;
      auto p =
          keypoint(context, binding_.objects[expr.index], domain_.nameOf(expr.keypoint), error);
      if (!p) return std::nullopt;
      return Value::ofPoint(*p);
    }
    case Kind::Tuple: {
      if (expr.args.size() != 3) {
        *error = "a point needs three coordinates";
        return std::nullopt;
      }
      Eigen::Vector3d p;
      for (int i = 0; i < 3; ++i) {
        auto v = evaluate(expr.args[i], context, error);
        if (!v) return std::nullopt;
        if (v->kind != Value::Kind::Number) {
          *error = "a point's coordinates must be lengths";
          return std::nullopt;
        }
        p[i] = v->number;
      }
      return Value::ofPoint(p);
    }
    case Kind::Call: {
      if (expr.index >= domain_.primitives.size()) break;
      const std::string& name = domain_.nameOf(domain_.primitives[expr.index].name);
      const PrimitiveDefinition* definition = registry_.find(name);
      if (!definition || !definition->compute) {
        *error = definition ? "'" + name + "' is a motion; it has no value"
                            : "the runtime has no value helper '" + name + "'";
        return std::nullopt;
      }
      std::vector<Value> args;
      for (const model::PolicyExpr& arg : expr.args) {
        auto v = evaluate(arg, context, error);
        if (!v) return std::nullopt;
        args.push_back(std::move(*v));
      }
      return definition->compute(args, context, error);
    }
  }
  *error = "a policy expression refers to a parameter or primitive that does not exist";
  return std::nullopt;
}

std::string PolicyRunner::render(const model::PolicyExpr& expr, const sim::World& world) const {
  using Kind = model::PolicyExpr::Kind;
  auto body = [&](std::uint32_t param) {
    if (param < binding_.objects.size() && binding_.objects[param] < world.bodyCount())
      return world.name(binding_.objects[param]);
    return param < policy_.params.size() ? domain_.nameOf(policy_.params[param].name)
                                         : std::string("?");
  };
  switch (expr.kind) {
    case Kind::Quantity: return quantity(expr.value, expr.quantity);
    case Kind::String: return "\"" + expr.text + "\"";
    case Kind::ObjectParam: return body(expr.index);
    case Kind::HyperParam: {
      if (expr.index >= policy_.hyperparams.size()) return "?";
      const model::HyperParam& h = policy_.hyperparams[expr.index];
      const double v = expr.index < binding_.hyperparameters.size()
                           ? binding_.hyperparameters[expr.index]
                           : h.default_value;
      return domain_.nameOf(h.name) + "=" + quantity(v, h.kind);
    }
    case Kind::Keypoint: return body(expr.index) + "." + domain_.nameOf(expr.keypoint);
    case Kind::Tuple:
    case Kind::Call: {
      std::string out;
      if (expr.kind == Kind::Call)
        out = expr.index < domain_.primitives.size()
                  ? domain_.nameOf(domain_.primitives[expr.index].name)
                  : "?";
      out += "(";
      for (std::size_t i = 0; i < expr.args.size(); ++i)
        out += (i ? ", " : "") + render(expr.args[i], world);
      return out + ")";
    }
  }
  return "?";
}

std::string describe(const PolicyReport& report) {
  std::ostringstream out;
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "%s after %.2f s", stepStatusName(report.status),
                report.end_time - report.start_time);
  out << buffer;
  if (!report.reason.empty()) out << ": " << report.reason;
  out << "\n";
  for (const StepReport& step : report.steps) {
    out << "  " << stepStatusName(step.outcome.status) << " " << step.call;
    std::snprintf(buffer, sizeof buffer, " in %.2f s", step.outcome.duration);
    out << buffer;
    if (step.outcome.has_target) {
      std::snprintf(buffer, sizeof buffer, ", %.2f mm / %.2f deg from the target",
                    step.outcome.position_error * 1e3, step.outcome.orientation_error * 180 / M_PI);
      out << buffer;
    }
    if (!step.outcome.reason.empty()) out << " — " << step.outcome.reason;
    out << "\n";
  }
  return out.str();
}

}  // namespace btgc::arm
