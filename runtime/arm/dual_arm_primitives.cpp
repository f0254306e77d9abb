#include "runtime/arm/dual_arm_primitives.h"

#include <cmath>
#include <functional>
#include <vector>

#include "runtime/arm/arm_run_context.h"
#include "runtime/arm/hand_motion.h"
#include "runtime/arm/ik.h"
#include "runtime/arm/motion_primitives.h"

namespace btgc::arm {
namespace {

constexpr double kPresentHeight = 0.30;  // m above the arms' bases, where a handover happens
constexpr double kHoverHeight = 0.08;    // m above a grip point before descending onto it
constexpr double kEndInset = 0.05;       // m from an object's end to where a hand grips it
constexpr double kGripDepth = 0.025;     // m below an object's top face for the TCP
constexpr double kBackOff = 0.10;        // m the letting-go hand retreats
// m between a carried object's bottom and the top of the surface it is carried onto, at least:
// a tree skips lift_together's lift once both hands hold (its goal is sensed), so the carry
// may start from the table, below a raised board.
constexpr double kCarryClearance = 0.05;

using Steps = std::vector<std::unique_ptr<PrimitiveStep>>;
// A stage makes its steps when it starts, from the world as it is then.
using Stage = std::function<bool(sim::World&, Steps*, std::string* reason)>;

// The TCP to a full pose (no 180° turn: the object's orientation matters).
class PoseMotion : public HandMotion {
 public:
  PoseMotion(sim::BodyIndex robot, const Eigen::Isometry3d& goal)
      : HandMotion("reach", robot), goal_(goal) {}

 protected:
  MotionPlan planMotion(const sim::World&, const JointVector& q0) override {
    return planReach(arm().chain, q0, arm().toBase(goal_), options().motion);
  }

 private:
  Eigen::Isometry3d goal_;
};

// The TCP by a world-frame offset along a straight line, orientation kept. Two hands carrying
// one object move at a slow common pace, so that both motions take exactly the time the pace
// sets (not each arm's own joint-speed limit) and neither hand pulls against the other.
constexpr double kTogetherSpeed = 0.06;  // m/s of the hands when they carry together
constexpr double kTogetherTolerance = 0.012;  // m: arrival of a hand that carries together

class Translate : public HandMotion {
 public:
  Translate(sim::BodyIndex robot, const Eigen::Vector3d& offset)
      : HandMotion("move", robot), offset_(offset) {}

 protected:
  MotionPlan planMotion(const sim::World&, const JointVector& q0) override {
    Eigen::Isometry3d goal = arm().base * arm().chain.tipPose(q0);
    goal.translation() += offset_;
    MotionOptions paced = options().motion;
    paced.limits.max_tcp_speed = kTogetherSpeed;
    return planStraightLine(arm().chain, q0, arm().toBase(goal), paced);
  }
  // Two joint servos holding one heavy object between them settle a few mm short of their
  // targets (the controller compensates the shared load only as forces at the grips).
  double positionTolerance() const override { return kTogetherTolerance; }

 private:
  Eigen::Vector3d offset_;
};

// Runs stages in order; the steps of one stage run side by side until all have succeeded.
class StagedStep : public PrimitiveStep {
 public:
  StagedStep(const char* what, std::vector<Stage> stages) : what_(what), stages_(std::move(stages)) {}

  StepStatus start(sim::World& world, ArmRunContext& context) override {
    context_ = &context;
    return nextStage(world);
  }

  StepStatus tick(sim::World& world, double dt) override {
    elapsed_ += dt;
    outcome_.duration = elapsed_;
    bool all_done = true;
    for (auto& step : running_) {
      if (step->outcome().status != StepStatus::Running) continue;
      const StepStatus status = step->tick(world, dt);
      if (status == StepStatus::Failure) return fail(world, step->outcome().reason);
      all_done = all_done && status == StepStatus::Success;
    }
    return all_done ? nextStage(world) : StepStatus::Running;
  }

  void halt(sim::World& world) override {
    for (auto& step : running_)
      if (step->outcome().status == StepStatus::Running) step->halt(world);
  }

 private:
  StepStatus nextStage(sim::World& world) {
    while (next_ < stages_.size()) {
      running_.clear();
      std::string reason;
      if (!stages_[next_++](world, &running_, &reason)) return fail(world, reason);
      bool any_running = false;
      for (auto& step : running_) {
        const StepStatus status = step->start(world, *context_);
        if (status == StepStatus::Failure) return fail(world, step->outcome().reason);
        any_running = any_running || status == StepStatus::Running;
      }
      if (any_running) return StepStatus::Running;
    }
    return finish(StepStatus::Success);
  }
  StepStatus fail(sim::World& world, const std::string& reason) {
    halt(world);
    return finish(StepStatus::Failure, what_ + std::string(": ") + reason);
  }

  const char* what_;
  std::vector<Stage> stages_;
  std::size_t next_ = 0;
  Steps running_;
  ArmRunContext* context_ = nullptr;
  double elapsed_ = 0;
};

// The object's longest horizontal axis in the world (its body x or y), unit, and half its length.
std::pair<Eigen::Vector3d, double> longAxis(const sim::World& world, sim::BodyIndex x) {
  const Eigen::Isometry3d pose = world.pose(x);
  const model::Shape& shape = world.shape(x);
  const bool along_x = shape.kind != model::Shape::Kind::Box || shape.size[0] >= shape.size[1];
  Eigen::Vector3d axis = pose.linear().col(along_x ? 0 : 1);
  axis.z() = 0;
  if (axis.norm() < 1e-6) axis = Eigen::Vector3d::UnitX();
  const double half = shape.kind == model::Shape::Kind::Box ? shape.size[along_x ? 0 : 1] / 2
                      : shape.kind == model::Shape::Kind::Cylinder ? shape.size[0]
                                                                   : shape.size[0];
  return {axis.normalized(), half};
}

double topOf(const sim::World& world, sim::BodyIndex x) {
  const model::Shape& shape = world.shape(x);
  const double h = shape.kind == model::Shape::Kind::Box ? shape.size[2] / 2
                   : shape.kind == model::Shape::Kind::Cylinder ? shape.size[1] / 2
                                                                : shape.size[0];
  return world.pose(x).translation().z() + h;
}

// Top-down hand orientation whose tool x lies along `axis` (fingers close across it), turned
// the way that points tool x away from the robot at `base`: the posture with the wrist in the
// middle of its range (the gripper is symmetric, so either way grips the same).
Eigen::Matrix3d acrossAxis(Eigen::Vector3d axis, const Eigen::Vector3d& base,
                           const Eigen::Vector3d& grip) {
  if (axis.dot(grip - base) < 0) axis = -axis;
  return topDownOrientation(std::atan2(axis.y(), axis.x()));
}

// A hand's grip point on x near the end towards `side` (a world point), TCP below the top face.
Eigen::Vector3d endGrip(const sim::World& world, sim::BodyIndex x, const Eigen::Vector3d& side) {
  auto [axis, half] = longAxis(world, x);
  const Eigen::Vector3d centre = world.pose(x).translation();
  if (axis.dot(side - centre) < 0) axis = -axis;
  Eigen::Vector3d p = centre + (half - kEndInset) * axis;
  p.z() = topOf(world, x) - kGripDepth;
  return p;
}

Eigen::Vector3d baseOf(const sim::World& world, sim::BodyIndex robot) {
  return world.basePose(robot).translation();
}

std::unique_ptr<PrimitiveStep> reachPose(sim::BodyIndex robot, const Eigen::Vector3d& p,
                                         const Eigen::Matrix3d& R) {
  Eigen::Isometry3d goal = Eigen::Isometry3d::Identity();
  goal.translation() = p;
  goal.linear() = R;
  return std::make_unique<PoseMotion>(robot, goal);
}

bool holds(const sim::World& world, sim::BodyIndex robot, sim::BodyIndex x, std::string* reason) {
  if (world.heldObject(robot) == x) return true;
  *reason = "'" + world.name(robot) + "' does not hold '" + world.name(x) + "'";
  return false;
}

}  // namespace

std::unique_ptr<PrimitiveStep> makeHandOver(sim::BodyIndex from, sim::BodyIndex to,
                                            sim::BodyIndex x) {
  auto receive = std::make_shared<Eigen::Vector3d>();
  auto across = std::make_shared<Eigen::Matrix3d>();
  std::vector<Stage> stages;
  // 1. `from` presents x at the middle, its long axis towards `to` and its free end beyond the
  //    middle; `to` opens.
  stages.push_back([=](sim::World& w, Steps* steps, std::string* reason) {
    if (!holds(w, from, x, reason)) return false;
    if (w.heldObject(to)) {
      *reason = "'" + w.name(to) + "' already holds something";
      return false;
    }
    const Eigen::Vector3d a = baseOf(w, from), b = baseOf(w, to);
    Eigen::Vector3d u = b - a;
    u.z() = 0;
    u.normalize();
    // Where x sits in the hand (TCP frame), then a hand orientation that points x's far part at
    // `to`: tool x along u when x's centre is ahead of the TCP along tool x, else against it.
    const Eigen::Isometry3d tcp = w.tcpPose(from);
    const Eigen::Vector3d centre_in_tcp = tcp.inverse() * w.pose(x).translation();
    const double sign = centre_in_tcp.x() >= 0 ? 1.0 : -1.0;
    const Eigen::Matrix3d R = topDownOrientation(std::atan2(sign * u.y(), sign * u.x()));
    Eigen::Vector3d middle = 0.5 * (a + b);
    middle.z() = 0.5 * (a.z() + b.z()) + kPresentHeight;
    const Eigen::Vector3d hand = middle - u * std::abs(centre_in_tcp.x());
    steps->push_back(reachPose(from, hand, R));
    steps->push_back(makeOpen(to));
    w.releaseWhenTaken(from);  // the grip moves to `to` in one instant
    return true;
  });
  // 2. `to` hovers above x's end towards it, then 3. descends onto it and 4. closes.
  stages.push_back([=](sim::World& w, Steps* steps, std::string*) {
    *receive = endGrip(w, x, baseOf(w, to));
    receive->z() = w.pose(x).translation().z();
    *across = acrossAxis(longAxis(w, x).first, baseOf(w, to), *receive);
    steps->push_back(reachPose(to, *receive + Eigen::Vector3d(0, 0, kHoverHeight), *across));
    return true;
  });
  stages.push_back([=](sim::World&, Steps* steps, std::string*) {
    steps->push_back(reachPose(to, *receive, *across));
    return true;
  });
  stages.push_back([=](sim::World&, Steps* steps, std::string*) {
    steps->push_back(makeClose(to));
    return true;
  });
  // 5. `from`, which let go of x when `to` gripped it, opens its fingers and 6. backs off.
  stages.push_back([=](sim::World& w, Steps* steps, std::string* reason) {
    if (!holds(w, to, x, reason)) return false;
    steps->push_back(makeOpen(from));
    return true;
  });
  stages.push_back([=](sim::World& w, Steps* steps, std::string* reason) {
    if (w.heldObject(from)) {
      *reason = "'" + w.name(from) + "' did not let go";
      return false;
    }
    steps->push_back(std::make_unique<Translate>(from, Eigen::Vector3d(0, 0, kBackOff)));
    return true;
  });
  return std::make_unique<StagedStep>("hand_over", std::move(stages));
}

namespace {

// The stages by which each hand grips x near the end towards its base, side by side: open,
// hover above the grip, descend onto it, close; then each must hold x. x stays where it is.
std::vector<Stage> gripEndStages(const std::vector<sim::BodyIndex>& hands, sim::BodyIndex x) {
  struct Grip {
    Eigen::Vector3d point;
    Eigen::Matrix3d across;
  };
  auto grips = std::make_shared<std::vector<Grip>>();
  std::vector<Stage> stages;
  stages.push_back([=](sim::World& w, Steps* steps, std::string* reason) {
    if (w.role(x) != model::BodyRole::Object) {
      *reason = "'" + w.name(x) + "' is not an object";
      return false;
    }
    const Eigen::Vector3d axis = longAxis(w, x).first;
    grips->clear();
    for (sim::BodyIndex hand : hands) {
      const Eigen::Vector3d point = endGrip(w, x, baseOf(w, hand));
      for (const Grip& other : *grips)
        if ((other.point - point).norm() < 0.05) {
          *reason = "'" + w.name(x) + "' is too short for two hands";
          return false;
        }
      grips->push_back({point, acrossAxis(axis, baseOf(w, hand), point)});
      steps->push_back(makeOpen(hand));
    }
    return true;
  });
  auto reachAll = [=](const Eigen::Vector3d& offset) {
    return [=](sim::World&, Steps* steps, std::string*) {
      for (std::size_t i = 0; i < hands.size(); ++i)
        steps->push_back(reachPose(hands[i], (*grips)[i].point + offset, (*grips)[i].across));
      return true;
    };
  };
  stages.push_back(reachAll(Eigen::Vector3d(0, 0, kHoverHeight)));
  stages.push_back(reachAll(Eigen::Vector3d::Zero()));
  stages.push_back([=](sim::World&, Steps* steps, std::string*) {
    for (sim::BodyIndex hand : hands) steps->push_back(makeClose(hand));
    return true;
  });
  stages.push_back([=](sim::World& w, Steps*, std::string* reason) {
    for (sim::BodyIndex hand : hands)
      if (!holds(w, hand, x, reason)) return false;
    return true;
  });
  return stages;
}

}  // namespace

std::unique_ptr<PrimitiveStep> makeGripEnd(sim::BodyIndex r, sim::BodyIndex x) {
  return std::make_unique<StagedStep>("grip_end", gripEndStages({r}, x));
}

std::unique_ptr<PrimitiveStep> makeLiftTogether(sim::BodyIndex a, sim::BodyIndex b,
                                                sim::BodyIndex x, double height) {
  std::vector<Stage> stages = gripEndStages({a, b}, x);
  stages.push_back([=](sim::World&, Steps* steps, std::string*) {
    steps->push_back(std::make_unique<Translate>(a, Eigen::Vector3d(0, 0, height)));
    steps->push_back(std::make_unique<Translate>(b, Eigen::Vector3d(0, 0, height)));
    return true;
  });
  return std::make_unique<StagedStep>("lift_together", std::move(stages));
}

std::unique_ptr<PrimitiveStep> makePlaceTogether(sim::BodyIndex a, sim::BodyIndex b,
                                                 sim::BodyIndex x, sim::BodyIndex s) {
  std::vector<Stage> stages;
  // 1. Raise x until its bottom clears s's top (when it is lower), then 2. carry it over s's
  //    centre at that height.
  stages.push_back([=](sim::World& w, Steps* steps, std::string* reason) {
    if (!holds(w, a, x, reason) || !holds(w, b, x, reason)) return false;
    const double bottom = 2 * w.pose(x).translation().z() - topOf(w, x);
    const double rise = topOf(w, s) + kCarryClearance - bottom;
    if (rise <= 0) return true;
    steps->push_back(std::make_unique<Translate>(a, Eigen::Vector3d(0, 0, rise)));
    steps->push_back(std::make_unique<Translate>(b, Eigen::Vector3d(0, 0, rise)));
    return true;
  });
  stages.push_back([=](sim::World& w, Steps* steps, std::string* reason) {
    if (!holds(w, a, x, reason) || !holds(w, b, x, reason)) return false;
    Eigen::Vector3d offset = w.pose(s).translation() - w.pose(x).translation();
    offset.z() = 0;
    steps->push_back(std::make_unique<Translate>(a, offset));
    steps->push_back(std::make_unique<Translate>(b, offset));
    return true;
  });
  // 3. Lower it until its bottom is 3 mm above s's top.
  stages.push_back([=](sim::World& w, Steps* steps, std::string* reason) {
    if (!holds(w, a, x, reason) || !holds(w, b, x, reason)) return false;
    const double bottom = 2 * w.pose(x).translation().z() - topOf(w, x);
    const double drop = bottom - (topOf(w, s) + 0.003);
    steps->push_back(std::make_unique<Translate>(a, Eigen::Vector3d(0, 0, -drop)));
    steps->push_back(std::make_unique<Translate>(b, Eigen::Vector3d(0, 0, -drop)));
    return true;
  });
  stages.push_back([=](sim::World&, Steps* steps, std::string*) {
    steps->push_back(makeOpen(a));
    steps->push_back(makeOpen(b));
    return true;
  });
  return std::make_unique<StagedStep>("place_together", std::move(stages));
}

bool setUpCarriedTogether(sim::World& world, const std::vector<sim::BodyIndex>& hands,
                          sim::BodyIndex x, double lift, std::string* reason) {
  Eigen::Isometry3d raised = world.pose(x);
  raised.translation().z() += lift;
  world.setObjectPose(x, raised);
  const Eigen::Vector3d axis = longAxis(world, x).first;
  ArmRunContext context;
  for (sim::BodyIndex robot : hands) {
    const Arm* arm = context.arm(world, robot, reason);
    if (!arm) return false;
    Eigen::Isometry3d grip = Eigen::Isometry3d::Identity();
    grip.translation() = endGrip(world, x, baseOf(world, robot));
    grip.linear() = acrossAxis(axis, baseOf(world, robot), grip.translation());
    const IkResult ik = solveIk(arm->chain, arm->toBase(grip), world.q(robot));
    if (!ik.ok) {
      *reason = "'" + world.name(robot) + "' cannot reach its grip on '" + world.name(x) +
                "': " + ik.reason;
      return false;
    }
    world.setJointPositions(robot, ik.q);
    world.gripWhereItIs(robot, x);
  }
  return true;
}

}  // namespace btgc::arm
