#include "runtime/arm/base_primitives.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "runtime/arm/arm_run_context.h"
#include "runtime/arm/hand_motion.h"
#include "runtime/arm/motion_primitives.h"

namespace btgc::arm {
namespace {

using Vec2 = Eigen::Vector2d;

constexpr double kCornerMargin = 0.02;  // m beyond the inflated footprint at a path's corners
// Stand-off candidates along a side: its middle and these offsets either way (within the side).
constexpr double kSideOffsets[] = {0.0, 0.15, 0.30};
constexpr double kOffsetPenalty = 2.0;  // m of path per m off the middle of the side

double wrapAngle(double a) { return std::remainder(a, 2 * M_PI); }

Eigen::Matrix2d rotation(double yaw) {
  Eigen::Matrix2d r;
  r << std::cos(yaw), -std::sin(yaw), std::sin(yaw), std::cos(yaw);
  return r;
}

// Distance from p to the rectangle (0 inside).
double distanceToFootprint(const Vec2& p, const Footprint& f) {
  const Vec2 local = rotation(-f.yaw) * (p - f.centre);
  const Vec2 outside = (local.cwiseAbs() - f.half).cwiseMax(0.0);
  return outside.norm();
}

double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// Does segment ab cross the rectangle (in its own frame, |x| <= hx, |y| <= hy)? Slab test.
bool segmentHitsBox(const Vec2& a, const Vec2& b, const Vec2& half) {
  double t0 = 0, t1 = 1;
  const Vec2 d = b - a;
  for (int i = 0; i < 2; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (std::abs(a[i]) > half[i]) return false;
      continue;
    }
    double lo = (-half[i] - a[i]) / d[i], hi = (half[i] - a[i]) / d[i];
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo);
    t1 = std::min(t1, hi);
    if (t0 > t1) return false;
  }
  return true;
}

// The distance between segment ab and the rectangle: 0 when they cross, else the least of the
// end points' distances to it and its corners' distances to the segment (exact for convex sets).
double segmentFootprintDistance(const Vec2& a, const Vec2& b, const Footprint& f) {
  const Eigen::Matrix2d to_local = rotation(-f.yaw);
  const Vec2 la = to_local * (a - f.centre), lb = to_local * (b - f.centre);
  if (segmentHitsBox(la, lb, f.half)) return 0;
  double d = std::min(distanceToFootprint(a, f), distanceToFootprint(b, f));
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      d = std::min(d, pointSegmentDistance(Vec2(sx * f.half.x(), sy * f.half.y()), la, lb));
  return d;
}

bool pointClear(const Vec2& p, const std::vector<Footprint>& obstacles, double radius,
                const Footprint** hit = nullptr) {
  for (const Footprint& f : obstacles)
    if (distanceToFootprint(p, f) < radius - 1e-9) {
      if (hit) *hit = &f;
      return false;
    }
  return true;
}

bool segmentClear(const Vec2& a, const Vec2& b, const std::vector<Footprint>& obstacles,
                  double radius) {
  for (const Footprint& f : obstacles)
    if (segmentFootprintDistance(a, b, f) < radius - 1e-9) return false;
  return true;
}

// ---- the footprint of one body, in its own frame

struct LocalBox {
  Vec2 min = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 max = Vec2::Constant(-std::numeric_limits<double>::infinity());
  bool empty() const { return !(min.x() <= max.x()); }
};

// The box around every contact solid of `body`, in the frame of `frame` (x, y only).
LocalBox boxAround(const sim::World& world, sim::BodyIndex body, const Eigen::Isometry3d& frame) {
  LocalBox box;
  const Eigen::Isometry3d to_frame = frame.inverse();
  for (const sim::World::Solid& s : world.solids()) {
    if (s.body != body) continue;
    const Eigen::Vector3d h = s.sphere ? Eigen::Vector3d::Constant(s.half_extents.x())
                                       : s.half_extents;
    for (int sx : {-1, 1})
      for (int sy : {-1, 1})
        for (int sz : {-1, 1}) {
          const Eigen::Vector3d corner =
              to_frame * (s.pose * Eigen::Vector3d(sx * h.x(), sy * h.y(), sz * h.z()));
          box.min = box.min.cwiseMin(corner.head<2>());
          box.max = box.max.cwiseMax(corner.head<2>());
        }
  }
  if (box.empty()) {
    // Not a contact solid (a region): its marked area.
    const model::Shape& shape = world.shape(body);
    if (shape.kind == model::Shape::Kind::Region || shape.kind == model::Shape::Kind::Box) {
      box.min = Vec2(-shape.size[0] / 2, -shape.size[1] / 2);
      box.max = -box.min;
    } else if (shape.kind != model::Shape::Kind::Urdf) {
      box.min = Vec2::Constant(-shape.size[0]);
      box.max = -box.min;
    }
  }
  return box;
}

double yawOf(const Eigen::Matrix3d& r) { return std::atan2(r(1, 0), r(0, 0)); }

// ---- profiles: turn on the spot, drive straight, each trapezoidal

struct Profile {
  double distance = 0, duration = 0, accel_time = 0, peak = 0, accel = 0;
  static Profile of(double distance, double max_speed, double max_accel) {
    Profile p;
    p.distance = std::abs(distance);
    p.accel = max_accel;
    if (p.distance < 1e-9) return p;
    if (p.distance < max_speed * max_speed / max_accel) {
      p.accel_time = std::sqrt(p.distance / max_accel);
      p.peak = max_accel * p.accel_time;
      p.duration = 2 * p.accel_time;
    } else {
      p.accel_time = max_speed / max_accel;
      p.peak = max_speed;
      p.duration = p.distance / max_speed + p.accel_time;
    }
    return p;
  }
  // Distance travelled, speed and acceleration at t.
  void sample(double t, double* s, double* v, double* a) const {
    t = std::clamp(t, 0.0, duration);
    if (duration == 0) {
      *s = distance, *v = 0, *a = 0;
    } else if (t < accel_time) {
      *s = 0.5 * accel * t * t, *v = accel * t, *a = accel;
    } else if (t > duration - accel_time) {
      const double r = duration - t;
      *s = distance - 0.5 * accel * r * r, *v = accel * r, *a = -accel;
    } else {
      *s = 0.5 * accel * accel_time * accel_time + peak * (t - accel_time), *v = peak, *a = 0;
    }
  }
};

struct BaseMove {
  sim::PlanarPose from;
  bool turn = false;  // else straight along `from.yaw`
  double amount = 0;  // rad (signed) or m
  Profile profile;

  sim::BaseSetpoint sample(double t) const {
    double s, v, a;
    profile.sample(t, &s, &v, &a);
    const double sign = amount < 0 ? -1 : 1;
    sim::BaseSetpoint sp;
    sp.pose = from;
    if (turn) {
      sp.pose.yaw = from.yaw + sign * s;
      sp.velocity.yaw = sign * v;
      sp.acceleration.yaw = sign * a;
    } else {
      const double c = std::cos(from.yaw), n = std::sin(from.yaw);
      sp.pose.x += c * s, sp.pose.y += n * s;
      sp.velocity.x = c * v, sp.velocity.y = n * v;
      sp.acceleration.x = c * a, sp.acceleration.y = n * a;
    }
    return sp;
  }
};

std::string formatPose(const sim::PlanarPose& p) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.2f, %.2f) facing %.0f deg", p.x, p.y,
                p.yaw * 180 / M_PI);
  return buffer;
}

// Drives the base to a goal (fixed, or a stand-off pose found at start) along a planned path.
class DriveBase : public PrimitiveStep {
 public:
  DriveBase(const char* what, sim::BodyIndex robot, const BaseMotionOptions& options)
      : what_(what), robot_(robot), options_(options) {}

  StepStatus start(sim::World& world, ArmRunContext& context) override {
    if (robot_ >= world.bodyCount() || world.role(robot_) != model::BodyRole::Robot)
      return fail("'" + world.name(robot_) + "' is not a robot");
    if (!world.hasMobileBase(robot_))
      return fail("robot '" + world.name(robot_) + "' has no mobile base (its URDF root is welded)");
    context_ = &context;
    torso_ = torsoJoint(world, robot_).value_or(-1);
    held_ = world.heldObject(robot_);
    // Before driving: a hand gripping a door's handle lets go (it would drag the door along),
    // and what the hand holds is lifted clear of what it stands on (it would drag across it).
    if (world.heldHandle(robot_)) prepare_.push_back(makeOpen(robot_));
    if (held_) prepare_.push_back(makeLift(robot_, options_.carry_lift));
    carry_ = held_.has_value();
    return startPreparation(world);
  }

  StepStatus tick(sim::World& world, double dt) override {
    elapsed_ += dt;
    outcome_.duration = elapsed_;
    if (!prepare_.empty()) {
      StepStatus s = prepare_.front()->tick(world, dt);
      if (s == StepStatus::Failure) return preparationFailed();
      if (s == StepStatus::Running) return StepStatus::Running;
      prepare_.erase(prepare_.begin());
      return startPreparation(world);
    }
    return drive(world, dt);
  }

  void halt(sim::World& world) override {
    if (!prepare_.empty()) prepare_.front()->halt(world);
    if (!world.hasMobileBase(robot_)) return;
    holdHere(world);
    holdArm(world, robot_);
  }

 protected:
  // The goal pose, or nullopt with *reason.
  virtual std::optional<sim::PlanarPose> goal(const sim::World& world, std::string* reason) = 0;
  // The torso height to work at the goal (nullopt: leave it where it is).
  virtual std::optional<double> torsoHeight(const sim::World&) { return std::nullopt; }
  const BaseMotionOptions& options() const { return options_; }
  sim::BodyIndex robot() const { return robot_; }

 private:
  StepStatus startPreparation(sim::World& world) {
    for (;;) {
      while (!prepare_.empty()) {
        StepStatus s = prepare_.front()->start(world, *context_);
        if (s == StepStatus::Failure) return preparationFailed();
        if (s == StepStatus::Running) return StepStatus::Running;
        prepare_.erase(prepare_.begin());
      }
      if (!carry_) return plan(world);
      // Once lifted, the held object is brought in close to the base, at the height it was
      // lifted to, so that it stays near the footprint the path keeps clear (carried at arm's
      // length it swung beside a cabinet and into it).
      carry_ = false;
      const Eigen::Isometry3d base = world.basePose(robot_);
      Eigen::Vector3d carry = base * Eigen::Vector3d(options_.carry_reach, 0, 0);
      carry.z() = world.tcpPose(robot_).translation().z();
      const double heading = std::atan2(base.linear()(1, 0), base.linear()(0, 0));
      prepare_.push_back(makeReach(robot_, carry, heading));
    }
  }

  StepStatus drive(sim::World& world, double dt) {
    if (held_ && world.heldObject(robot_) != held_)
      return fail("dropped '" + world.name(*held_) + "'");
    const sim::PlanarPose now = world.basePlanarPose(robot_);
    const sim::PlanarPose& sp = world.baseSetpoint(robot_).pose;
    const double lag = std::hypot(sp.x - now.x, sp.y - now.y);
    if (lag > options_.blocked_error) {
      holdHere(world);
      return fail(format("the base is blocked: %.2f m behind its setpoint", lag));
    }
    drive_time_ += dt;
    if (drive_time_ < std::max(total_, torso_duration_)) {
      command(world, drive_time_ + 0.5 * dt);
      return StepStatus::Running;
    }
    command(world, std::max(total_, torso_duration_));
    measure(world);
    const sim::PlanarPose v = world.basePlanarVelocity(robot_);
    const bool arrived = outcome_.position_error <= options_.position_tolerance &&
                         outcome_.orientation_error <= options_.heading_tolerance &&
                         std::hypot(v.x, v.y) <= options_.arrival_speed;
    if (arrived)
      return finish(StepStatus::Success, "at " + formatPose(now) + format(", %.1f m driven", length_));
    if (drive_time_ > std::max(total_, torso_duration_) + options_.settle_time)
      return fail(format("timed out %.1f mm / %.1f deg from the goal",
                         outcome_.position_error * 1e3, outcome_.orientation_error * 180 / M_PI));
    return StepStatus::Running;
  }

  StepStatus fail(const std::string& reason) {
    return finish(StepStatus::Failure, what_ + std::string(": ") + reason);
  }
  StepStatus preparationFailed() {
    const std::string reason = prepare_.front()->outcome().reason;
    prepare_.clear();
    return fail("before driving: " + reason);
  }

  StepStatus plan(sim::World& world) {
    std::string reason;
    const std::optional<sim::PlanarPose> target = goal(world, &reason);
    if (!target) return fail(reason);
    goal_ = *target;
    outcome_.has_target = true;
    outcome_.target = Eigen::Vector3d(goal_.x, goal_.y, world.basePose(robot_).translation().z());
    const sim::PlanarPose start = world.basePlanarPose(robot_);
    BasePath path = planBasePath(Vec2(start.x, start.y), Vec2(goal_.x, goal_.y),
                                 fixtureFootprints(world), options_.robot_radius);
    if (!path.ok) return fail(path.reason);
    length_ = path.length;
    // Turn towards each leg, drive it; at the end turn to the goal heading.
    sim::PlanarPose at = start;
    auto addTurn = [&](double to_yaw) {
      const double amount = wrapAngle(to_yaw - at.yaw);
      if (std::abs(amount) < 1e-6) return;
      moves_.push_back(BaseMove{at, true, amount,
                                Profile::of(amount, options_.max_turn_rate,
                                            options_.max_turn_acceleration)});
      at.yaw += amount;
    };
    for (std::size_t i = 1; i < path.points.size(); ++i) {
      const Vec2 leg = path.points[i] - Vec2(at.x, at.y);
      if (leg.norm() < 1e-6) continue;
      addTurn(std::atan2(leg.y(), leg.x()));
      moves_.push_back(BaseMove{at, false, leg.norm(),
                                Profile::of(leg.norm(), options_.max_speed,
                                            options_.max_acceleration)});
      at.x = path.points[i].x(), at.y = path.points[i].y();
    }
    addTurn(goal_.yaw);
    for (const BaseMove& m : moves_) total_ += m.profile.duration;
    holdArm(world, robot_);  // the arm holds still while the base drives
    arm_hold_ = world.setpoint(robot_).q;
    if (torso_ >= 0) {
      if (const std::optional<double> height = torsoHeight(world)) {
        const sim::JointLimit& limit = world.jointLimits(robot_)[torso_];
        torso_from_ = arm_hold_[torso_];
        torso_to_ = std::clamp(*height, limit.lower, limit.upper);
        // Minimum jerk: peak speed 1.875 d/T at half the joint's limit, peak acceleration
        // 5.77 d/T² under the arm's trajectory bound.
        const double d = std::abs(torso_to_ - torso_from_);
        const double fastest =
            std::max(1.875 * d / (0.5 * limit.max_velocity), std::sqrt(5.77 * d / 4.0));
        // The torso ends with the drive (so that nothing moves once the base has arrived: a
        // tree that senses the place in reach then halts the drive); when it needs longer, the
        // base waits for it at the start.
        if (d > 0) torso_duration_ = std::max(fastest, total_);
        base_delay_ = std::max(0.0, torso_duration_ - total_);
      }
    }
    command(world, 0);
    return StepStatus::Running;
  }

  void command(sim::World& world, double t) {
    t_total_ = t;
    t = std::max(0.0, t - base_delay_);
    sim::BaseSetpoint sp;
    if (moves_.empty()) {
      sp.pose = goal_;
    } else {
      std::size_t i = 0;
      while (i + 1 < moves_.size() && t > moves_[i].profile.duration) t -= moves_[i++].profile.duration;
      sp = moves_[i].sample(t);
      if (i + 1 == moves_.size() && t >= moves_[i].profile.duration) sp.pose = goal_;
    }
    world.setBaseSetpoint(robot_, sp);
    if (torso_duration_ > 0) {
      // The torso moves to its height while the base drives (minimum jerk).
      const double T = torso_duration_, tau = std::clamp(t_total_ / T, 0.0, 1.0);
      const double d = torso_to_ - torso_from_;
      sim::JointSetpoint arm{arm_hold_, Eigen::VectorXd::Zero(arm_hold_.size()),
                             Eigen::VectorXd::Zero(arm_hold_.size())};
      arm.q[torso_] = torso_from_ + d * (10 * std::pow(tau, 3) - 15 * std::pow(tau, 4) + 6 * std::pow(tau, 5));
      arm.qdot[torso_] = d / T * (30 * tau * tau - 60 * std::pow(tau, 3) + 30 * std::pow(tau, 4));
      arm.qddot[torso_] = d / (T * T) * (60 * tau - 180 * tau * tau + 120 * std::pow(tau, 3));
      world.setSetpoint(robot_, arm);
    }
  }

  void holdHere(sim::World& world) {
    world.setBaseSetpoint(robot_, sim::BaseSetpoint{world.basePlanarPose(robot_), {}, {}});
  }

  void measure(const sim::World& world) {
    const sim::PlanarPose now = world.basePlanarPose(robot_);
    outcome_.position_error = std::hypot(goal_.x - now.x, goal_.y - now.y);
    outcome_.orientation_error = std::abs(wrapAngle(goal_.yaw - now.yaw));
  }

  const char* what_;
  sim::BodyIndex robot_;
  BaseMotionOptions options_;
  ArmRunContext* context_ = nullptr;
  std::optional<sim::BodyIndex> held_;
  std::vector<std::unique_ptr<PrimitiveStep>> prepare_;  // run in order before the drive
  bool carry_ = false;  // the carry reach is still to be added after the lift
  sim::PlanarPose goal_;
  std::vector<BaseMove> moves_;
  double total_ = 0, length_ = 0, elapsed_ = 0, drive_time_ = 0, t_total_ = 0;
  int torso_ = -1;  // the torso's index among the arm joints, when the chain has one
  Eigen::VectorXd arm_hold_;
  double torso_from_ = 0, torso_to_ = 0, torso_duration_ = 0, base_delay_ = 0;
};

class MoveBase : public DriveBase {
 public:
  MoveBase(sim::BodyIndex robot, const Eigen::Vector3d& point, double yaw,
           const BaseMotionOptions& options)
      : DriveBase("move_base", robot, options), goal_{point.x(), point.y(), yaw} {}

 protected:
  std::optional<sim::PlanarPose> goal(const sim::World&, std::string*) override { return goal_; }

 private:
  sim::PlanarPose goal_;
};

class Navigate : public DriveBase {
 public:
  Navigate(sim::BodyIndex robot, sim::BodyIndex place, const BaseMotionOptions& options)
      : DriveBase("navigate", robot, options), place_(place) {}

 protected:
  std::optional<sim::PlanarPose> goal(const sim::World& world, std::string* reason) override {
    return standOffPose(world, robot(), place_, options(), reason);
  }
  std::optional<double> torsoHeight(const sim::World& world) override {
    return torsoHeightFor(world, robot(), place_);
  }

 private:
  sim::BodyIndex place_;
};

}  // namespace

std::vector<Footprint> fixtureFootprints(const sim::World& world) {
  std::vector<Footprint> out;
  for (const sim::World::Solid& s : world.solids()) {
    if (world.role(s.body) != model::BodyRole::Fixture) continue;
    Footprint f;
    f.body = s.body;
    f.centre = s.pose.translation().head<2>();
    if (s.sphere) {
      f.half = Vec2::Constant(s.half_extents.x());
    } else {
      // The box's outline seen from above, in the frame of its yaw.
      f.yaw = yawOf(s.pose.linear());
      const Eigen::Matrix3d r =
          Eigen::AngleAxisd(-f.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * s.pose.linear();
      for (int i = 0; i < 2; ++i)
        f.half[i] = r.row(i).cwiseAbs().dot(s.half_extents);
    }
    out.push_back(f);
  }
  return out;
}

BasePath planBasePath(const Vec2& start, const Vec2& goal, const std::vector<Footprint>& all,
                      double radius) {
  BasePath out;
  if (!pointClear(goal, all, radius)) {
    out.reason = format("the goal (%.2f, %.2f) is inside an obstacle", goal.x(), goal.y()) +
                 format(" (within %.2f m of a fixture's footprint)", radius);
    return out;
  }
  // A fixture the base already overlaps (a door opened beside it) does not bar its way out:
  // nothing collides with the base, and the way out is all that is left.
  std::vector<Footprint> obstacles;
  for (const Footprint& f : all)
    if (distanceToFootprint(start, f) >= radius - 1e-9) obstacles.push_back(f);
  std::vector<Vec2> nodes{start, goal};
  const double grow = radius + kCornerMargin;
  for (const Footprint& f : obstacles)
    for (int sx : {-1, 1})
      for (int sy : {-1, 1}) {
        const Vec2 corner =
            f.centre + rotation(f.yaw) * Vec2(sx * (f.half.x() + grow), sy * (f.half.y() + grow));
        if (pointClear(corner, obstacles, radius)) nodes.push_back(corner);
      }
  // Dijkstra over the visibility graph (edges tested lazily).
  const std::size_t n = nodes.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> previous(n, n);
  std::vector<bool> done(n, false);
  dist[0] = 0;
  for (;;) {
    std::size_t u = n;
    for (std::size_t i = 0; i < n; ++i)
      if (!done[i] && std::isfinite(dist[i]) && (u == n || dist[i] < dist[u])) u = i;
    if (u == n || u == 1) break;
    done[u] = true;
    for (std::size_t v = 0; v < n; ++v) {
      if (done[v]) continue;
      const double d = dist[u] + (nodes[v] - nodes[u]).norm();
      if (d < dist[v] && segmentClear(nodes[u], nodes[v], obstacles, radius)) {
        dist[v] = d;
        previous[v] = u;
      }
    }
  }
  if (!std::isfinite(dist[1])) {
    out.reason = format("no path from (%.2f, %.2f)", start.x(), start.y()) +
                 format(" to (%.2f, %.2f) keeps clear of the fixtures", goal.x(), goal.y());
    return out;
  }
  for (std::size_t v = 1; v != n; v = previous[v]) out.points.push_back(nodes[v]);
  std::reverse(out.points.begin(), out.points.end());
  out.points.insert(out.points.begin(), start);  // (node 0's own entry is not walked)
  out.points.erase(std::unique(out.points.begin(), out.points.end()), out.points.end());
  out.length = dist[1];
  out.ok = true;
  return out;
}

std::optional<sim::PlanarPose> standOffPose(const sim::World& world, sim::BodyIndex robot,
                                            sim::BodyIndex place, const BaseMotionOptions& options,
                                            std::string* reason) {
  const Eigen::Isometry3d frame = world.pose(place);
  const LocalBox box = boxAround(world, place, frame);
  if (box.empty()) {
    *reason = "'" + world.name(place) + "' has no footprint to stand in front of";
    return std::nullopt;
  }
  Vec2 centre = 0.5 * (box.min + box.max);
  const Vec2 half = 0.5 * (box.max - box.min);
  // A fixture with an opening is worked from the side it opens to, from in front of the
  // opening (not of an open door), and one with a hinged door from further back and towards
  // its handle, so that the arm can follow the handle round to open (docs/worlds.md).
  std::optional<Vec2> opens_to;
  double face_distance = -1;  // from `centre` to the opening's plane, when there is one
  double lateral_centre = 0, distance = options.robot_radius + options.clearance;
  const auto opening = world.linkPose(place, "opening");
  const auto interior = world.interior(place);
  if (opening && interior) {
    const Vec2 o = (frame.inverse() * opening->translation()).head<2>();
    const Vec2 c = (frame.inverse() * interior->pose.translation()).head<2>();
    const Vec2 d = o - c;
    opens_to = std::abs(d.x()) >= std::abs(d.y()) ? Vec2(d.x() > 0 ? 1 : -1, 0)
                                                 : Vec2(0, d.y() > 0 ? 1 : -1);
    centre = c;
    face_distance = opens_to->dot(d);
    const auto joint = world.articulation(place);
    const auto handle = world.linkPose(place, "handle");
    if (joint && joint->revolute && handle) {
      // Where the handle is with the door shut (the door may stand open now).
      const Eigen::Vector3d shut =
          joint->origin + Eigen::AngleAxisd(joint->lower - joint->position, joint->axis) *
                              (handle->translation() - joint->origin);
      const Vec2 along(-opens_to->y(), opens_to->x());
      lateral_centre = along.dot((frame.inverse() * shut).head<2>() - c);
      distance = std::max(distance, options.door_standoff);
    }
  }
  const std::vector<Footprint> obstacles = fixtureFootprints(world);
  const sim::PlanarPose start = world.basePlanarPose(robot);
  const Eigen::Matrix2d to_world = rotation(yawOf(frame.linear()));
  const Vec2 origin = frame.translation().head<2>();
  std::optional<sim::PlanarPose> best;
  double best_cost = std::numeric_limits<double>::infinity();
  std::string last_reason;
  for (const Vec2& normal : {Vec2(1, 0), Vec2(-1, 0), Vec2(0, 1), Vec2(0, -1)}) {
    if (opens_to && normal != *opens_to) continue;
    const Vec2 along(-normal.y(), normal.x());
    const double side_half = std::abs(along.dot(half));
    const double reach_out = face_distance >= 0 ? face_distance : std::abs(normal.dot(half));
    for (double offset : kSideOffsets)
      for (int sign : {1, -1}) {
        if (offset == 0 && sign < 0) continue;
        if (offset > side_half) continue;
        const Vec2 local =
            centre + normal * (reach_out + distance) + along * (lateral_centre + sign * offset);
        const Vec2 at = origin + to_world * local;
        const Vec2 facing = -(to_world * normal);
        BasePath path =
            planBasePath(Vec2(start.x, start.y), at, obstacles, options.robot_radius);
        if (!path.ok) {
          last_reason = path.reason;
          continue;
        }
        const double cost = path.length + kOffsetPenalty * offset;
        if (cost < best_cost) {
          best_cost = cost;
          best = sim::PlanarPose{at.x(), at.y(), std::atan2(facing.y(), facing.x())};
        }
      }
  }
  if (!best)
    *reason = "no stand-off pose in front of '" + world.name(place) + "' can be reached: " +
              last_reason;
  return best;
}

double workHeight(const sim::World& world, sim::BodyIndex place) {
  if (const auto interior = world.interior(place))
    return interior->pose.translation().z() - interior->half_extents.z();
  double top = -std::numeric_limits<double>::infinity();
  for (const sim::World::Solid& s : world.solids())
    if (s.body == place) {
      const Eigen::Vector3d h = s.sphere ? Eigen::Vector3d::Constant(s.half_extents.x())
                                         : s.half_extents;
      top = std::max(top, s.pose.translation().z() + s.pose.linear().row(2).cwiseAbs().dot(h));
    }
  return std::isfinite(top) ? top : world.pose(place).translation().z();
}

std::optional<double> torsoHeightFor(const sim::World& world, sim::BodyIndex robot,
                                     sim::BodyIndex place) {
  const Eigen::Isometry3d base = world.basePose(robot);
  // The shoulder lift joint (0.78601 m above the Fetch's base at torso 0, robot_facts.md 2.5)
  // a hand's length (0.305 m from wrist flex to TCP) and 10 cm above the work surface: the hand
  // then works top-down with the forearm near level.
  constexpr double kShoulderAtZeroTorso = 0.78601, kAboveSurface = 0.305 + 0.10;
  return workHeight(world, place) + kAboveSurface - kShoulderAtZeroTorso - base.translation().z();
}

std::optional<int> torsoJoint(const sim::World& world, sim::BodyIndex robot) {
  if (!world.hasMobileBase(robot)) return std::nullopt;
  ArmRunContext context;
  std::string error;
  const Arm* arm = context.arm(world, robot, &error);
  if (!arm) return std::nullopt;
  for (int i = 0; i < arm->chain.dof(); ++i)
    if (arm->chain.joints()[i].kind == ChainJoint::Kind::Prismatic) return i;
  return std::nullopt;
}

void placeInHandCarried(sim::World& world, sim::BodyIndex robot, sim::BodyIndex x,
                        const BaseMotionOptions& options) {
  if (world.hasMobileBase(robot)) {
    ArmRunContext context;
    std::string error;
    if (const Arm* arm = context.arm(world, robot, &error)) {
      const Eigen::Isometry3d base = world.basePose(robot);
      Eigen::Isometry3d carry = Eigen::Isometry3d::Identity();
      carry.translation() = base * Eigen::Vector3d(options.carry_reach, 0, 0);
      carry.translation().z() = (world.pose(x) * world.graspPoint(x)).z() + options.carry_lift;
      carry.linear() = topDownOrientation(yawOf(base.linear()));
      const IkResult ik = solveIk(arm->chain, arm->toBase(carry), world.q(robot));
      if (ik.ok) world.setJointPositions(robot, ik.q);
    }
  }
  world.placeInHand(robot, x);
}

std::unique_ptr<PrimitiveStep> makeMoveBase(sim::BodyIndex robot, const Eigen::Vector3d& point,
                                            double yaw, const BaseMotionOptions& options) {
  return std::make_unique<MoveBase>(robot, point, yaw, options);
}

std::unique_ptr<PrimitiveStep> makeNavigate(sim::BodyIndex robot, sim::BodyIndex place,
                                            const BaseMotionOptions& options) {
  return std::make_unique<Navigate>(robot, place, options);
}

}  // namespace btgc::arm
