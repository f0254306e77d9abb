#include "runtime/arm/motion_primitives.h"

#include <cmath>
#include <cstdio>

#include "runtime/arm/arm_run_context.h"
#include "runtime/arm/hand_motion.h"

namespace btgc::arm {
namespace {
// The arc a hand at `target` would follow with a hinged door's handle: the door's hinge, and the
// angle from where the door stands to the further of its limits (at most kArcToCheck), when
// the target is at a handle or straight above it (the approach before gripping it).
struct HandleArc {
  Eigen::Vector3d axis, origin;
  double angle = 0;
};
constexpr double kArcToCheck = 2 * M_PI / 3;
constexpr double kHandleAbove = 0.20;  // m: how far above a handle a reach still goes to it

std::optional<HandleArc> handleArcAt(const sim::World& world, const Eigen::Vector3d& target) {
  for (sim::BodyIndex b = 0; b < world.bodyCount(); ++b) {
    if (world.role(b) != model::BodyRole::Fixture) continue;
    const auto joint = world.articulation(b);
    const auto handle = world.linkPose(b, "handle");
    if (!joint || !joint->revolute || !handle) continue;
    const Eigen::Vector3d d = target - handle->translation();
    if (d.head<2>().norm() > 0.01 || d.z() < -0.01 || d.z() > kHandleAbove) continue;
    const bool opening = joint->position - joint->lower < joint->upper - joint->position;
    const double room = opening ? joint->upper - joint->position : joint->position - joint->lower;
    return HandleArc{joint->axis, joint->origin,
                     (opening ? 1.0 : -1.0) * std::min(room, kArcToCheck)};
  }
  return std::nullopt;
}

class Reach : public HandMotion {
 public:
  Reach(sim::BodyIndex robot, const Eigen::Vector3d& target, double yaw)
      : HandMotion("reach", robot), target_(target), yaw_(yaw) {}

 protected:
  MotionPlan planMotion(const sim::World& world, const JointVector& q0) override {
    const std::optional<HandleArc> arc = handleArcAt(world, target_);
    MotionPlan best;
    std::vector<MotionPlan> alternatives;
    for (double yaw : {yaw_, yaw_ + M_PI}) {
      Eigen::Isometry3d goal = Eigen::Isometry3d::Identity();
      goal.translation() = target_;
      goal.linear() = topDownOrientation(yaw);
      MotionPlan plan = planReach(arm().chain, q0, arm().toBase(goal), options().motion,
                                  arc ? &alternatives : nullptr);
      if (!plan.ok) {
        if (best.reason.empty()) best.reason = plan.reason;  // the reason for the yaw asked for
        continue;
      }
      // The gripper is symmetric: take the turn that ends in the better posture.
      if (!best.ok || planCost(arm().chain, q0, plan, options().motion) <
                          planCost(arm().chain, q0, best, options().motion))
        best = std::move(plan);
    }
    if (!arc || !best.ok) return best;
    // At a door's handle, the posture is the one from which the hand can follow the handle
    // round furthest (the reach's own choice when it does as well as any).
    double best_reach = arcFollowed(*arc, best);
    for (MotionPlan& alternative : alternatives) {
      if (best_reach >= 1) break;
      const double reach = arcFollowed(*arc, alternative);
      if (reach > best_reach + 1e-9) {
        best_reach = reach;
        best = std::move(alternative);
      }
    }
    return best;
  }

 private:
  // The fraction of the arc the hand could follow from where the plan leaves it (0..1).
  double arcFollowed(const HandleArc& arc, const MotionPlan& plan) const {
    const JointVector& q = plan.trajectory.finalConfiguration();
    const Eigen::Isometry3d start = arm().base * arm().chain.tipPose(q);
    std::vector<Eigen::Isometry3d> poses;
    for (const Eigen::Isometry3d& pose : arcWaypoints(start, arc.origin, arc.axis, arc.angle, kArcChord))
      poses.push_back(arm().toBase(pose));
    return planCartesianPath(arm().chain, q, poses, options().motion).feasible_fraction;
  }

  static constexpr double kArcChord = 6 * M_PI / 180;  // coarser than a swing's: a check only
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

class RequireEmpty : public PrimitiveStep {
 public:
  explicit RequireEmpty(sim::BodyIndex robot) : robot_(robot) {}
  StepStatus start(sim::World& world, ArmRunContext&) override {
    if (const auto held = world.heldObject(robot_))
      return finish(StepStatus::Failure, "require_empty: the hand holds '" + world.name(*held) +
                                             "'; the policy needs it empty");
    return finish(StepStatus::Success);
  }
  StepStatus tick(sim::World&, double) override { return outcome_.status; }

 private:
  sim::BodyIndex robot_;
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

std::unique_ptr<PrimitiveStep> makeRequireEmpty(sim::BodyIndex robot) {
  return std::make_unique<RequireEmpty>(robot);
}

}  // namespace btgc::arm
