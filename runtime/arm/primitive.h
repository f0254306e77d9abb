// Motion primitives as coroutine-like steps, and the one registry that names them.
//
// A step is created from its evaluated arguments, then driven by whoever advances the world:
//     status = step->start(world, context);
//     while (status == StepStatus::Running) { world.advance(dt); status = step->tick(world, dt); }
// start() and tick() read the world and command the next joint setpoint / gripper width; they
// never advance time themselves. A finished step reports SUCCESS or FAILURE with a reason and,
// for hand motions, the final TCP-to-target error (feedback for the grounding engine).
//
// The registry maps primitive names (as declared in stdlib/std/*.btg) to either a step factory
// (open, close, reach, lift, retreat, wait) or a value helper (above, place_point). Everything is
// registered explicitly in registerStandardPrimitives(); issue 5's primitives (pull, push, press,
// tilt, move_base) are added there the same way.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runtime/sim/world.h"

namespace btgc::arm {

class ArmRunContext;
struct EvaluationContext;

enum class StepStatus { Running, Success, Failure };
const char* stepStatusName(StepStatus status);  // "RUNNING", "SUCCESS", "FAILURE"

// An evaluated argument or helper result. Quantities are SI (m, rad, s, kg).
struct Value {
  enum class Kind { Number, Point, Body, Text } kind = Kind::Number;
  double number = 0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // world frame
  sim::BodyIndex body = 0;
  std::string text;

  static Value ofNumber(double v);
  static Value ofPoint(const Eigen::Vector3d& p);
  static Value ofBody(sim::BodyIndex b);
  static Value ofText(std::string t);
};
const char* valueKindName(Value::Kind kind);  // "number", "point", "object", "text"

// How a finished step went. Hand motions fill the target and the final errors.
struct StepOutcome {
  StepStatus status = StepStatus::Running;
  std::string reason;  // FAILURE: why, in a sentence; SUCCESS: optional detail
  bool has_target = false;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  // TCP target position, world frame
  double position_error = 0;     // m, measured TCP to target when the step ended
  double orientation_error = 0;  // rad
  double duration = 0;           // s of world time the step took
  // How much of the step was done when it ended: 1 on success; on failure, how far it got (the
  // part of a path planned before it left the workspace, of a trajectory tracked before a
  // collision stopped it), 0 when nothing tells. Feedback for the hyperparameter search.
  double completed = 0;
};

class PrimitiveStep {
 public:
  virtual ~PrimitiveStep() = default;
  virtual StepStatus start(sim::World& world, ArmRunContext& context) = 0;
  // Called after the world has advanced `dt` seconds since start() or the previous tick().
  virtual StepStatus tick(sim::World& world, double dt) = 0;
  // Stops the motion: the arm holds where it is. No call follows.
  virtual void halt(sim::World& world) {}
  const StepOutcome& outcome() const { return outcome_; }

 protected:
  StepStatus finish(StepStatus status, std::string reason = {});
  StepOutcome outcome_;
};

// Arguments are checked by the factory: a wrong count or kind yields nullptr and *error.
using StepFactory = std::function<std::unique_ptr<PrimitiveStep>(const std::vector<Value>& args,
                                                                 std::string* error)>;
using ValueHelper = std::function<std::optional<Value>(
    const std::vector<Value>& args, const EvaluationContext& context, std::string* error)>;

struct PrimitiveDefinition {
  StepFactory make_step;  // exactly one of the two is set
  ValueHelper compute;
};

class PrimitiveRegistry {
 public:
  void add(const std::string& name, PrimitiveDefinition definition);
  const PrimitiveDefinition* find(const std::string& name) const;
  std::vector<std::string> names() const;

 private:
  std::map<std::string, PrimitiveDefinition> definitions_;
};

// open, close, reach, lift, retreat, wait, above, place_point.
void registerStandardPrimitives(PrimitiveRegistry& registry);
// A registry with the standard primitives.
const PrimitiveRegistry& standardPrimitives();

}  // namespace btgc::arm
