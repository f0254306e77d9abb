// Private to runtime/arm: the base of every step that moves the hand along a planned joint
// trajectory (reach, lift, retreat, and the fixture motions swing, pull, push, press). It plans at
// start, tracks the trajectory, fails when the arm is blocked, a held object is lost or the hand or
// the arm runs into something (runtime/arm/collision_watch.h), and succeeds on arrival.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "runtime/arm/arm_run_context.h"
#include "runtime/arm/collision_watch.h"
#include "runtime/arm/primitive.h"

namespace btgc::arm {

inline std::string format(const char* pattern, double a, double b = 0) {
  char buffer[200];
  std::snprintf(buffer, sizeof buffer, pattern, a, b);
  return buffer;
}


// The arm keeps its last commanded configuration, at rest.
inline void holdArm(sim::World& world, sim::BodyIndex robot) {
  sim::JointSetpoint hold = world.setpoint(robot);
  if (hold.q.size() == 0) hold.q = world.q(robot);
  hold.qdot = Eigen::VectorXd::Zero(hold.q.size());
  hold.qddot.resize(0);
  world.setSetpoint(robot, hold);
}

// A hand motion: plan a trajectory at start, track it, then wait for arrival.
class HandMotion : public PrimitiveStep {
 public:
  HandMotion(const char* what, sim::BodyIndex robot) : what_(what), robot_(robot) {}

  StepStatus start(sim::World& world, ArmRunContext& context) override {
    std::string error;
    arm_ = context.arm(world, robot_, &error);
    if (!arm_) return finish(StepStatus::Failure, error);
    options_ = &context.options();
    const sim::JointSetpoint& current = world.setpoint(robot_);
    const JointVector q0 =
        current.q.size() == arm_->chain.dof() ? current.q : JointVector(world.q(robot_));
    MotionPlan plan = planMotion(world, q0);
    if (!plan.ok) {
      outcome_.completed = plan.feasible_fraction;
      return finish(StepStatus::Failure, what_ + std::string(": ") + plan.reason);
    }
    target_ = arm_->base * plan.target;
    outcome_.has_target = true;
    outcome_.target = target_.translation();
    trajectory_ = std::move(plan.trajectory);
    held_ = world.heldObject(robot_);
    CollisionTolerances watched;
    watched.fixtures = plan.straight_line;  // see collision_watch.h: joint-space moves
    watch_.emplace(world, robot_, outcome_.target, watched);
    command(world, 0);
    return StepStatus::Running;
  }

  StepStatus tick(sim::World& world, double dt) override {
    elapsed_ += dt;
    outcome_.duration = elapsed_;
    if (trajectory_.duration() > 0)
      outcome_.completed = std::min(1.0, elapsed_ / trajectory_.duration());
    measure(world);
    if (held_ && world.heldObject(robot_) != held_)
      return finish(StepStatus::Failure,
                    what_ + std::string(": dropped '") + world.name(*held_) + "'");
    if (const std::optional<Collision> hit = watch_->check(world)) {
      holdHere(world);
      return finish(StepStatus::Failure, what_ + std::string(": ") + hit->describe(world));
    }
    const JointVector q = world.q(robot_);
    const JointVector lag = (q - world.setpoint(robot_).q).cwiseAbs();
    int worst;
    if (lag.maxCoeff(&worst) > options_->blocked_joint_error) {
      holdHere(world);
      return finish(StepStatus::Failure,
                    what_ + std::string(": the arm is blocked: joint '") +
                        arm_->chain.joints()[worst].name +
                        format("' lags its setpoint by %.2f rad (a collision, or a load beyond "
                               "the torque limits)",
                               lag[worst]));
    }
    if (elapsed_ < trajectory_.duration()) {
      command(world, elapsed_ + 0.5 * dt);  // the setpoint holds for the next dt: aim mid-way
      return StepStatus::Running;
    }
    command(world, trajectory_.duration());
    const bool arrived = outcome_.position_error <= positionTolerance() &&
                         outcome_.orientation_error <= options_->orientation_tolerance &&
                         world.qdot(robot_).cwiseAbs().maxCoeff() <= options_->arrival_speed;
    if (arrived) return finish(StepStatus::Success);
    if (elapsed_ > trajectory_.duration() + options_->settle_time)
      return finish(
          StepStatus::Failure,
          what_ + format(": timed out %.1f mm / %.1f deg from the target",
                         outcome_.position_error * 1e3, outcome_.orientation_error * 180 / M_PI));
    return StepStatus::Running;
  }

  void halt(sim::World& world) override {
    if (arm_) holdHere(world);
  }

 protected:
  // The motion from q0, with its target in the arm's base frame.
  virtual MotionPlan planMotion(const sim::World& world, const JointVector& q0) = 0;
  // How close the TCP must come to the target to have arrived (ArmOptions, unless a motion
  // under a shared load allows more).
  virtual double positionTolerance() const { return options_->position_tolerance; }
  const Arm& arm() const { return *arm_; }
  const ArmOptions& options() const { return *options_; }
  sim::BodyIndex robot() const { return robot_; }

 private:
  void command(sim::World& world, double t) {
    const TrajectorySample s = trajectory_.sample(t);
    world.setSetpoint(robot_, sim::JointSetpoint{s.q, s.qdot, s.qddot});
  }
  void holdHere(sim::World& world) {
    const Eigen::VectorXd q = world.q(robot_);
    world.setSetpoint(robot_, sim::JointSetpoint{q, Eigen::VectorXd::Zero(q.size()), {}});
  }
  void measure(const sim::World& world) {
    const Eigen::Isometry3d tcp = world.tcpPose(robot_);
    outcome_.position_error = positionError(tcp, target_);
    outcome_.orientation_error = orientationError(tcp, target_);
  }

  const char* what_;
  sim::BodyIndex robot_;
  const Arm* arm_ = nullptr;
  const ArmOptions* options_ = nullptr;
  JointTrajectory trajectory_;
  Eigen::Isometry3d target_ = Eigen::Isometry3d::Identity();
  std::optional<sim::BodyIndex> held_;
  std::optional<CollisionWatch> watch_;
  double elapsed_ = 0;
};

}  // namespace btgc::arm
