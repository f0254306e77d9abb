#include "runtime/arm/fixture_primitives.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "runtime/arm/hand_motion.h"

namespace btgc::arm {
namespace {

constexpr double kChord = 3 * M_PI / 180;  // rad per waypoint along a door's arc
constexpr double kSlideStep = 0.01;        // m per waypoint along a drawer's slide

// The articulation of the fixture whose handle the robot grips, or a reason why there is none.
std::optional<sim::World::Articulation> grippedArticulation(const sim::World& world,
                                                            sim::BodyIndex robot,
                                                            std::string* reason) {
  const auto fixture = world.heldHandle(robot);
  if (!fixture) {
    *reason = "the hand grips no handle (close the gripper on one first)";
    return std::nullopt;
  }
  auto joint = world.articulation(*fixture);
  if (!joint) *reason = "'" + world.name(*fixture) + "' has no moving part";
  return joint;
}

// A path of TCP poses from the current one, each made by `transform(k)` (world frame).
class FixtureMotion : public HandMotion {
 public:
  using HandMotion::HandMotion;

 protected:
  // The world-frame TCP poses after the start, or nullopt with *reason.
  virtual std::optional<std::vector<Eigen::Isometry3d>> path(const sim::World& world,
                                                              const Eigen::Isometry3d& start,
                                                              std::string* reason) = 0;

  MotionPlan planMotion(const sim::World& world, const JointVector& q0) override {
    MotionPlan plan;
    const Eigen::Isometry3d start = arm().base * arm().chain.tipPose(q0);
    auto poses = path(world, start, &plan.reason);
    if (!poses) return plan;
    std::vector<Eigen::Isometry3d> in_base;
    for (const Eigen::Isometry3d& pose : *poses) in_base.push_back(arm().toBase(pose));
    return planCartesianPath(arm().chain, q0, in_base, options().motion);
  }
};

class Swing : public FixtureMotion {
 public:
  Swing(sim::BodyIndex robot, const Eigen::Vector3d& hinge, double angle)
      : FixtureMotion("swing", robot), hinge_(hinge), angle_(angle) {}

 protected:
  std::optional<std::vector<Eigen::Isometry3d>> path(const sim::World& world,
                                                      const Eigen::Isometry3d& start,
                                                      std::string* reason) override {
    auto joint = grippedArticulation(world, robot(), reason);
    if (!joint) return std::nullopt;
    if (!joint->revolute) {
      *reason = "the gripped part slides; use pull or push";
      return std::nullopt;
    }
    // The door turns no further than its stops, and the hand with it: a swing past one ends
    // there (a door pushed shut is shut, however far the push was meant to go).
    const double angle =
        std::clamp(angle_, joint->lower - joint->position, joint->upper - joint->position);
    return arcWaypoints(start, hinge_, joint->axis, angle, kChord);
  }

 private:
  Eigen::Vector3d hinge_;
  double angle_;
};

class Slide : public FixtureMotion {
 public:
  Slide(sim::BodyIndex robot, double distance, bool out)
      : FixtureMotion(out ? "pull" : "push", robot), distance_(distance), out_(out) {}

 protected:
  std::optional<std::vector<Eigen::Isometry3d>> path(const sim::World& world,
                                                      const Eigen::Isometry3d& start,
                                                      std::string* reason) override {
    auto joint = grippedArticulation(world, robot(), reason);
    if (!joint) return std::nullopt;
    if (joint->revolute) {
      *reason = "the gripped part turns on a hinge; use swing";
      return std::nullopt;
    }
    const Eigen::Vector3d direction = (out_ ? 1.0 : -1.0) * joint->axis;
    // As a swing: a drawer slides no further than its stops.
    const double room = out_ ? joint->upper - joint->position : joint->position - joint->lower;
    const double distance = std::min(distance_, std::max(0.0, room));
    const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(distance) / kSlideStep)));
    std::vector<Eigen::Isometry3d> poses;
    for (int k = 1; k <= steps; ++k) {
      Eigen::Isometry3d pose = start;
      pose.translation() += direction * (distance * k / steps);
      poses.push_back(pose);
    }
    return poses;
  }

 private:
  double distance_;
  bool out_;
};

class Press : public HandMotion {
 public:
  Press(sim::BodyIndex robot, const Eigen::Vector3d& target)
      : HandMotion("press", robot), target_(target) {}

 protected:
  MotionPlan planMotion(const sim::World&, const JointVector& q0) override {
    Eigen::Isometry3d goal = arm().base * arm().chain.tipPose(q0);
    goal.translation() = target_;
    return planStraightLine(arm().chain, q0, arm().toBase(goal), options().motion);
  }

 private:
  Eigen::Vector3d target_;
};

// Tilts the held object about its mouth. A vessel that stands upright may tip any way, and the
// arm reaches some ways only (tipping away from the base carries a far hand out of reach, towards
// it a near one into the arm): away from the base first, then towards it, then to either side,
// the first that plans. A tilted vessel turns on in the plane it is tilted in (back upright too).
class Tilt : public HandMotion {
 public:
  Tilt(sim::BodyIndex robot, double angle) : HandMotion("tilt", robot), angle_(angle) {}

 protected:
  MotionPlan planMotion(const sim::World& world, const JointVector& q0) override {
    MotionPlan plan;
    const auto held = world.heldObject(robot());
    if (!held) {
      plan.reason = "the hand holds nothing to tilt";
      return plan;
    }
    const Eigen::Isometry3d start = arm().base * arm().chain.tipPose(q0);
    const Eigen::Vector3d pivot = world.mouthPoint(*held).value_or(start.translation());
    const Eigen::Vector3d down = -Eigen::Vector3d::UnitZ(), tool = start.linear().col(2);
    std::vector<Eigen::Vector3d> axes;
    if (down.cross(tool).norm() > kUprightSine) {
      axes.push_back(down.cross(tool).normalized());
    } else {
      Eigen::Vector3d away = pivot - world.basePose(robot()).translation();
      away.z() = 0;
      if (away.norm() < 1e-6) away = Eigen::Vector3d::UnitX();
      const Eigen::Vector3d tangential = Eigen::Vector3d::UnitZ().cross(away.normalized());
      axes = {tangential, -tangential, away.normalized(), -away.normalized()};
    }
    for (const Eigen::Vector3d& axis : axes) {
      MotionPlan attempt = planCartesianPath(arm().chain, q0, path(start, pivot, axis),
                                             options().motion);
      if (attempt.ok) return attempt;
      if (plan.reason.empty()) plan = std::move(attempt);  // the first direction's reason
    }
    return plan;
  }

 private:
  // TCP poses (base frame) turning the hand about `axis` through the pivot, from the present
  // tilt about that axis (straight down to the tool's approach axis) to angle_.
  std::vector<Eigen::Isometry3d> path(const Eigen::Isometry3d& start, const Eigen::Vector3d& pivot,
                                      const Eigen::Vector3d& axis) const {
    const Eigen::Vector3d down = -Eigen::Vector3d::UnitZ(), tool = start.linear().col(2);
    const double current = std::atan2(down.cross(tool).dot(axis), down.dot(tool));
    const double turn = angle_ - current;
    const int chords = std::max(1, static_cast<int>(std::ceil(std::abs(turn) / kChord)));
    std::vector<Eigen::Isometry3d> poses;
    for (int k = 1; k <= chords; ++k) {
      const Eigen::AngleAxisd rotation(turn * k / chords, axis);
      Eigen::Isometry3d pose = start;
      pose.linear() = rotation * start.linear();
      pose.translation() = pivot + rotation * (start.translation() - pivot);
      poses.push_back(arm().toBase(pose));
    }
    return poses;
  }

  static constexpr double kUprightSine = 0.02;  // sin of ~1°: a tool this close to down is upright
  double angle_;
};

}  // namespace

std::unique_ptr<PrimitiveStep> makeTilt(sim::BodyIndex robot, double angle) {
  return std::make_unique<Tilt>(robot, angle);
}

std::unique_ptr<PrimitiveStep> makeSwing(sim::BodyIndex robot, const Eigen::Vector3d& hinge,
                                         double angle) {
  return std::make_unique<Swing>(robot, hinge, angle);
}
std::unique_ptr<PrimitiveStep> makePull(sim::BodyIndex robot, double distance, bool out) {
  return std::make_unique<Slide>(robot, distance, out);
}
std::unique_ptr<PrimitiveStep> makePress(sim::BodyIndex robot, const Eigen::Vector3d& target) {
  return std::make_unique<Press>(robot, target);
}

}  // namespace btgc::arm
