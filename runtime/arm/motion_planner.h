// Plans the hand motions the primitives need as joint trajectories:
//  - a straight Cartesian line (approach, descend, lift, retreat): IK at waypoints every
//    `waypoint_spacing` along the line, each solve warm-started from the previous one, joined
//    by a spline; so the hand really moves along the line (a top grasp descends vertically);
//  - a reach: the straight line when it is feasible, otherwise a minimum-jerk joint-space move
//    to an IK solution of the target (when the line leaves the workspace or needs a flip). The
//    joint-space goal is the better of the solutions seeded from the current configuration and
//    from the middle of the joint ranges (planCost), so a long move ends in a posture with room
//    to move on, not wherever the warm start happened to converge.
#pragma once

#include <string>
#include <vector>

#include "runtime/arm/ik.h"
#include "runtime/arm/trajectory.h"

namespace btgc::arm {

struct MotionOptions {
  IkOptions ik;
  TrajectoryLimits limits;
  double waypoint_spacing = 0.01;          // m between IK waypoints on a line
  double rotation_spacing = 0.1;           // rad between waypoints when the hand turns
  double max_rotation_speed = 1.0;         // rad/s of the hand along a line
  double max_joint_jump = 0.35;            // rad between neighbouring waypoints; more = a flip
  bool allow_joint_space_fallback = true;  // reach only
  double motion_weight = 0.25;             // planCost: weight of the joint distance travelled
};

struct MotionPlan {
  bool ok = false;
  JointTrajectory trajectory;
  bool straight_line = false;  // false: a joint-space move
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  IkResult final_ik;   // the solve for the target pose
  // When !ok: the fraction of a line's or path's length that could be planned before it left
  // the workspace (for a reach with no solution, its line's); 1 when ok.
  double feasible_fraction = 0;
  std::string reason;  // when !ok: why, for the user (IK's reason when IK failed)
};

// The hand moves from its pose at q_start to `target` along a straight line (orientation
// slerped). Fails when a waypoint has no IK solution or needs a joint jump.
MotionPlan planStraightLine(const KinematicChain& chain, const JointVector& q_start,
                            const Eigen::Isometry3d& target, const MotionOptions& options = {});

// The hand through `waypoints` (poses in the base frame, in order, each a short step from the
// previous: an arc is given as its chords), IK warm-started waypoint to waypoint, one spline.
// Fails like planStraightLine. Used for the fixture motions (a door's arc).
MotionPlan planCartesianPath(const KinematicChain& chain, const JointVector& q_start,
                             const std::vector<Eigen::Isometry3d>& waypoints,
                             const MotionOptions& options = {});

// The hand's poses along an arc of `angle` (rad, signed) about the axis through `origin`, one per
// chord of at most `chord` rad, the last at the arc's end; the hand keeps its orientation (a
// door's handle turns in the grip). Any frame, the same for all arguments.
std::vector<Eigen::Isometry3d> arcWaypoints(const Eigen::Isometry3d& start,
                                            const Eigen::Vector3d& origin,
                                            const Eigen::Vector3d& axis, double angle,
                                            double chord);

// How good a plan's end posture is: its limit proximity plus motion_weight × |q_end − q_start|².
// Lower is better; used to choose among alternative goals.
double planCost(const KinematicChain& chain, const JointVector& q_start, const MotionPlan& plan,
                const MotionOptions& options);

// A straight line if possible, else (when allowed) a joint-space move.
// With `alternatives`, every feasible move it considered is appended there too (the line when it
// plans, the joint-space move to each IK solution, also from the start nudged in fixed patterns)
// for a caller that knows more about what comes next; the plan returned is the same.
MotionPlan planReach(const KinematicChain& chain, const JointVector& q_start,
                     const Eigen::Isometry3d& target, const MotionOptions& options = {},
                     std::vector<MotionPlan>* alternatives = nullptr);

}  // namespace btgc::arm
