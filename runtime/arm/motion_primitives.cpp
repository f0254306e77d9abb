#include "runtime/arm/motion_primitives.h"

#include <cmath>
#include <cstdio>

#include "runtime/arm/arm_run_context.h"

namespace btgc::arm {
namespace {

std::string format(const char* pattern, double a, double b = 0) {
  char buffer[200];
  std::snprintf(buffer, sizeof buffer, pattern, a, b);
  return buffer;
}

// The arm keeps its last commanded configuration, at rest.
void holdArm(sim::World& world, sim::BodyIndex robot) {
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
    if (!plan.ok) return finish(StepStatus::Failure, what_ + std::string(": ") + plan.reason);
    target_ = arm_->base * plan.target;
    outcome_.has_target = true;
    outcome_.target = target_.translation();
    trajectory_ = std::move(plan.trajectory);
    held_ = world.heldObject(robot_);
    command(world, 0);
    return StepStatus::Running;
  }

  StepStatus tick(sim::World& world, double dt) override {
    elapsed_ += dt;
    outcome_.duration = elapsed_;
    measure(world);
    if (held_ && world.heldObject(robot_) != held_)
      return finish(StepStatus::Failure,
                    what_ + std::string(": dropped '") + world.name(*held_) + "'");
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
    const bool arrived = outcome_.position_error <= options_->position_tolerance &&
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
  double elapsed_ = 0;
};

class Reach : public HandMotion {
 public:
  Reach(sim::BodyIndex robot, const Eigen::Vector3d& target, double yaw)
      : HandMotion("reach", robot), target_(target), yaw_(yaw) {}

 protected:
  MotionPlan planMotion(const sim::World& world, const JointVector& q0) override {
    MotionPlan best;
    for (double yaw : {yaw_, yaw_ + M_PI}) {
      Eigen::Isometry3d goal = Eigen::Isometry3d::Identity();
      goal.translation() = target_;
      goal.linear() = topDownOrientation(yaw);
      MotionPlan plan = planReach(arm().chain, q0, arm().toBase(goal), options().motion);
      if (!plan.ok) {
        if (best.reason.empty()) best.reason = plan.reason;  // the reason for the yaw asked for
        continue;
      }
      // The gripper is symmetric: take the turn that ends in the better posture.
      if (!best.ok || planCost(arm().chain, q0, plan, options().motion) <
                          planCost(arm().chain, q0, best, options().motion))
        best = std::move(plan);
    }
    return best;
  }

 private:
  Eigen::Vector3d target_;
  double yaw_;
};

// A straight line by `offset` (world frame) from the hand's pose at q0, orientation kept.
class StraightMove : public HandMotion {
 public:
  StraightMove(const char* what, sim::BodyIndex robot, double distance, bool along_tool)
      : HandMotion(what, robot), distance_(distance), along_tool_(along_tool) {}

 protected:
  MotionPlan planMotion(const sim::World& world, const JointVector& q0) override {
    const Eigen::Isometry3d start = arm().base * arm().chain.tipPose(q0);
    const Eigen::Vector3d direction =
        along_tool_ ? Eigen::Vector3d(-start.linear().col(2)) : Eigen::Vector3d::UnitZ();
    Eigen::Isometry3d goal = start;
    goal.translation() += distance_ * direction;
    return planStraightLine(arm().chain, q0, arm().toBase(goal), options().motion);
  }

 private:
  double distance_;
  bool along_tool_;
};

// Open or close the gripper and wait until the fingers stop.
class GripperMotion : public PrimitiveStep {
 public:
  GripperMotion(sim::BodyIndex robot, bool open) : robot_(robot), open_(open) {}

  StepStatus start(sim::World& world, ArmRunContext& context) override {
    if (robot_ >= world.bodyCount() || world.role(robot_) != model::BodyRole::Robot)
      return finish(StepStatus::Failure, "not a robot");
    if (world.gripperMaxWidth(robot_) <= 0)
      return finish(StepStatus::Failure, "robot '" + world.name(robot_) + "' has no gripper");
    options_ = &context.options();
    holdArm(world, robot_);
    world.setGripperCommand(robot_, open_ ? world.gripperMaxWidth(robot_) : 0.0);
    last_width_ = world.gripperWidth(robot_);
    return StepStatus::Running;
  }

  StepStatus tick(sim::World& world, double dt) override {
    elapsed_ += dt;
    outcome_.duration = elapsed_;
    const double width = world.gripperWidth(robot_);
    if (std::abs(width - last_width_) > 1e-4) {
      last_width_ = width;
      still_ = 0;
    } else {
      still_ += dt;
    }
    const double goal = world.gripperCommand(robot_);
    const bool there = std::abs(width - goal) < 1e-3;
    const bool stopped = still_ >= options_->gripper_stall_time;
    if (open_) {
      if (there) return finish(StepStatus::Success);
      if (stopped)
        return finish(StepStatus::Failure, format("open: the fingers stopped at %.1f mm of %.1f mm",
                                                  width * 1e3, goal * 1e3));
    } else if (there || stopped) {
      const auto held = world.heldObject(robot_);
      return finish(StepStatus::Success,
                    held ? "holding '" + world.name(*held) + "'" : "closed on nothing");
    }
    if (elapsed_ > options_->gripper_timeout)
      return finish(StepStatus::Failure,
                    std::string(open_ ? "open" : "close") + ": the gripper did not finish in time");
    return StepStatus::Running;
  }

 private:
  sim::BodyIndex robot_;
  bool open_;
  const ArmOptions* options_ = nullptr;
  double elapsed_ = 0, still_ = 0, last_width_ = 0;
};

class Wait : public PrimitiveStep {
 public:
  explicit Wait(double seconds) : seconds_(seconds) {}
  StepStatus start(sim::World&, ArmRunContext&) override {
    return seconds_ <= 0 ? finish(StepStatus::Success) : StepStatus::Running;
  }
  StepStatus tick(sim::World&, double dt) override {
    elapsed_ += dt;
    outcome_.duration = elapsed_;
    // The tolerance keeps summed rounding of dt from adding a tick (wait(0.1) at 200 Hz: 20).
    return elapsed_ >= seconds_ - 1e-9 ? finish(StepStatus::Success) : StepStatus::Running;
  }

 private:
  double seconds_, elapsed_ = 0;
};

}  // namespace

std::unique_ptr<PrimitiveStep> makeOpen(sim::BodyIndex robot) {
  return std::make_unique<GripperMotion>(robot, true);
}
std::unique_ptr<PrimitiveStep> makeClose(sim::BodyIndex robot) {
  return std::make_unique<GripperMotion>(robot, false);
}
std::unique_ptr<PrimitiveStep> makeReach(sim::BodyIndex robot, const Eigen::Vector3d& target,
                                         double yaw) {
  return std::make_unique<Reach>(robot, target, yaw);
}
std::unique_ptr<PrimitiveStep> makeLift(sim::BodyIndex robot, double distance) {
  return std::make_unique<StraightMove>("lift", robot, distance, false);
}
std::unique_ptr<PrimitiveStep> makeRetreat(sim::BodyIndex robot, double distance) {
  return std::make_unique<StraightMove>("retreat", robot, distance, true);
}
std::unique_ptr<PrimitiveStep> makeWait(double seconds) { return std::make_unique<Wait>(seconds); }

}  // namespace btgc::arm
