#include "runtime/arm/motion_primitives.h"

#include <cmath>
#include <cstdio>

#include "runtime/arm/arm_run_context.h"
#include "runtime/arm/hand_motion.h"

namespace btgc::arm {
namespace {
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
      const auto handle = world.heldHandle(robot_);
      return finish(StepStatus::Success,
                    held     ? "holding '" + world.name(*held) + "'"
                    : handle ? "holding the handle of '" + world.name(*handle) + "'"
                             : "closed on nothing");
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
