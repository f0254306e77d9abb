#include "runtime/arm/motion_planner.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace btgc::arm {
namespace {

// A straight line slower than this (s) is compared with the joint-space move, and given up for
// it only when it is this many times slower: the lines of a tabletop arm keep their hand on a
// known path (a joint-space move chosen at 2x swept a Panda's hand through a block).
constexpr double kSlowLine = 20.0;
constexpr double kSlowLineFactor = 4.0;
constexpr int kNudgedSeeds = 6;
constexpr double kNudge = 0.3;  // rad (m for a prismatic joint: the torso stays in its range)

// Where the IK of a joint-space reach starts: the present configuration and the middle of the
// joint ranges (the reach's own choice), then, for the alternatives, the present configuration
// nudged by kNudge in a few fixed patterns. The present configuration may be singular (a Fetch's
// arm stretched out straight at zero), and a descent from a singular start ends on whichever
// branch millimetres decide: a torso 3 mm higher gave the Fetch a wrist-flipped grip on a door
// handle, from which the door's arc ran into the shoulder pan's limit at 75°. The nudged starts
// find the other branches near the present one.
std::vector<JointVector> reachSeeds(const KinematicChain& chain, const JointVector& q_start) {
  std::vector<JointVector> seeds{q_start, chain.centreConfiguration()};
  for (int pattern = 0; pattern < kNudgedSeeds; ++pattern) {
    JointVector q = q_start;
    const double sign = pattern % 2 ? 1.0 : -1.0;
    for (int i = 0; i < q.size(); ++i) q[i] += sign * kNudge * ((i + pattern) % 3 - 1);
    seeds.push_back(chain.clampToLimits(q));
  }
  return seeds;
}

}  // namespace

MotionPlan planStraightLine(const KinematicChain& chain, const JointVector& q_start,
                            const Eigen::Isometry3d& target, const MotionOptions& options) {
  MotionPlan plan;
  plan.target = target;
  plan.straight_line = true;
  const Eigen::Isometry3d start = chain.tipPose(q_start);
  const double length = positionError(start, target);
  const double turn = orientationError(start, target);
  const int pieces =
      std::max(1, static_cast<int>(std::ceil(std::max(length / options.waypoint_spacing,
                                                      turn / options.rotation_spacing))));
  const Eigen::Quaterniond r0(start.linear()), r1(target.linear());

  std::vector<JointVector> knots{q_start};
  IkOptions ik = options.ik;
  ik.restarts = 0;  // a waypoint far from its predecessor's solution is a flip, not a solution
  for (int k = 1; k <= pieces; ++k) {
    const double s = static_cast<double>(k) / pieces;
    Eigen::Isometry3d waypoint = Eigen::Isometry3d::Identity();
    waypoint.translation() = (1 - s) * start.translation() + s * target.translation();
    waypoint.linear() = r0.slerp(s, r1).toRotationMatrix();
    IkResult solved = solveIk(chain, waypoint, knots.back(), ik);
    if (!solved.ok) {
      plan.final_ik = solved;
      plan.feasible_fraction = static_cast<double>(k - 1) / pieces;
      plan.reason = "the straight line to the target leaves the arm's workspace " +
                    std::to_string(static_cast<int>(std::lround(s * length * 1000))) +
                    " mm along: " + solved.reason;
      return plan;
    }
    if ((solved.q - knots.back()).cwiseAbs().maxCoeff() > options.max_joint_jump) {
      plan.final_ik = solved;
      plan.feasible_fraction = static_cast<double>(k - 1) / pieces;
      plan.reason = "the straight line to the target needs the arm to flip its configuration";
      return plan;
    }
    knots.push_back(solved.q);
    if (k == pieces) plan.final_ik = solved;
  }
  // The hand's pace along the line: the minimum-jerk peak rate 1.875/T times the length.
  const double paced = std::max(1.875 * length / options.limits.max_tcp_speed,
                                1.875 * turn / options.max_rotation_speed);
  plan.trajectory.append(chain, JointPath(std::move(knots)), options.limits, paced);
  plan.ok = true;
  plan.feasible_fraction = 1;
  return plan;
}

MotionPlan planCartesianPath(const KinematicChain& chain, const JointVector& q_start,
                             const std::vector<Eigen::Isometry3d>& waypoints,
                             const MotionOptions& options) {
  MotionPlan plan;
  plan.straight_line = false;
  if (waypoints.empty()) {
    plan.reason = "the path has no waypoints";
    return plan;
  }
  plan.target = waypoints.back();
  std::vector<JointVector> knots{q_start};
  IkOptions ik = options.ik;
  ik.restarts = 0;
  Eigen::Isometry3d previous = chain.tipPose(q_start);
  double length = 0, turn = 0;
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    length += positionError(previous, waypoints[k]);
    turn += orientationError(previous, waypoints[k]);
    previous = waypoints[k];
    IkResult solved = solveIk(chain, waypoints[k], knots.back(), ik);
    if (!solved.ok || (solved.q - knots.back()).cwiseAbs().maxCoeff() > options.max_joint_jump) {
      plan.final_ik = solved;
      plan.feasible_fraction = static_cast<double>(k) / waypoints.size();
      plan.reason = "the path leaves the arm's workspace " +
                    std::to_string(static_cast<int>(std::lround(length * 1000))) + " mm along" +
                    (solved.ok ? std::string(": the arm would have to flip its configuration")
                               : ": " + solved.reason);
      return plan;
    }
    knots.push_back(solved.q);
    if (k + 1 == waypoints.size()) plan.final_ik = solved;
  }
  const double paced = std::max(1.875 * length / options.limits.max_tcp_speed,
                                1.875 * turn / options.max_rotation_speed);
  plan.trajectory.append(chain, JointPath(std::move(knots)), options.limits, paced);
  plan.ok = true;
  plan.feasible_fraction = 1;
  return plan;
}

std::vector<Eigen::Isometry3d> arcWaypoints(const Eigen::Isometry3d& start,
                                            const Eigen::Vector3d& origin,
                                            const Eigen::Vector3d& axis, double angle,
                                            double chord) {
  const int chords = std::max(1, static_cast<int>(std::ceil(std::abs(angle) / chord)));
  std::vector<Eigen::Isometry3d> poses;
  for (int k = 1; k <= chords; ++k) {
    Eigen::Isometry3d pose = start;
    pose.translation() =
        origin + Eigen::AngleAxisd(angle * k / chords, axis) * (start.translation() - origin);
    poses.push_back(pose);
  }
  return poses;
}

double planCost(const KinematicChain& chain, const JointVector& q_start, const MotionPlan& plan,
                const MotionOptions& options) {
  const JointVector& q = plan.trajectory.finalConfiguration();
  return chain.limitProximity(q) + options.motion_weight * (q - q_start).squaredNorm();
}

MotionPlan planReach(const KinematicChain& chain, const JointVector& q_start,
                     const Eigen::Isometry3d& target, const MotionOptions& options,
                     std::vector<MotionPlan>* alternatives) {
  MotionPlan line = planStraightLine(chain, q_start, target, options);
  if (alternatives && line.ok) alternatives->push_back(line);
  if (!options.allow_joint_space_fallback) return line;
  // A line that winds the arm through its redundancy (a Fetch starting with its arm stretched
  // out and the hand turning 90° on the way: 294 s for 0.6 m) loses to a joint-space move.
  if (line.ok && line.trajectory.duration() <= kSlowLine && !alternatives) return line;

  MotionPlan plan;
  plan.target = target;
  const std::vector<JointVector> seeds = reachSeeds(chain, q_start);
  for (std::size_t n = 0; n < seeds.size(); ++n) {
    if (n >= 2 && !alternatives) break;
    // The nudged starts only add alternatives: no random restarts, no reason when they fail.
    IkOptions ik = options.ik;
    if (n >= 2) ik.restarts = 0;
    IkResult solved = solveIk(chain, target, seeds[n], ik);
    if (!solved.ok && n >= 2) continue;
    if (!solved.ok) {
      if (plan.reason.empty()) plan.reason = solved.reason;
      if (!plan.ok) plan.final_ik = std::move(solved);
      continue;
    }
    MotionPlan candidate;
    candidate.ok = true;
    candidate.feasible_fraction = 1;
    candidate.target = target;
    candidate.trajectory.append(chain, JointPath({q_start, solved.q}), options.limits);
    candidate.final_ik = std::move(solved);
    if (alternatives) alternatives->push_back(candidate);
    if (n < 2 && (!plan.ok || planCost(chain, q_start, candidate, options) <
                                  planCost(chain, q_start, plan, options)))
      plan = std::move(candidate);
  }
  if (line.ok && (line.trajectory.duration() <= kSlowLine || !plan.ok ||
                  line.trajectory.duration() <= kSlowLineFactor * plan.trajectory.duration()))
    return line;
  if (plan.ok) plan.reason.clear();
  if (!plan.ok) plan.feasible_fraction = line.feasible_fraction;  // how near the line came
  return plan;
}

}  // namespace btgc::arm
