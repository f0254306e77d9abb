// Smooth joint trajectories. A trajectory is a list of segments; each segment is a joint-space
// path q(s), s in [0, 1], through evenly spaced knots (two knots: a straight line in joint space;
// more: a Catmull-Rom spline through IK solutions of Cartesian waypoints), traversed with the
// minimum-jerk timing s(t) = 10τ³ − 15τ⁴ + 6τ⁵. Velocity is continuous everywhere and zero at
// segment ends; a two-knot segment is exactly the minimum-jerk joint motion.
// Durations come from the joint velocity limits with a margin (and acceleration bounds).
#pragma once

#include <vector>

#include "runtime/arm/kinematic_chain.h"

namespace btgc::arm {

struct TrajectoryLimits {
  double velocity_fraction = 0.5;  // of each joint's URDF velocity limit
  double max_acceleration = 4.0;   // rad/s² (m/s² for prismatic joints), every joint
  double max_tcp_speed = 0.25;     // m/s along Cartesian segments (set by their planner)
  double min_duration = 0.1;       // s, so tiny moves still settle smoothly
};

// q(s) through knots at s = k / (N - 1).
class JointPath {
 public:
  explicit JointPath(std::vector<JointVector> knots);  // at least one knot
  JointVector position(double s) const;
  JointVector derivative(double s) const;        // dq/ds
  JointVector secondDerivative(double s) const;  // d²q/ds² (jumps at knots)
  const std::vector<JointVector>& knots() const { return knots_; }
  const JointVector& start() const { return knots_.front(); }
  const JointVector& end() const { return knots_.back(); }

 private:
  // Hermite data of the piece containing s: local u in [0, 1], end points, tangents per unit u.
  void piece(double s, double* u, int* k, JointVector* m0, JointVector* m1) const;
  std::vector<JointVector> knots_;
};

struct TrajectorySample {
  JointVector q, qdot, qddot;
};

class JointTrajectory {
 public:
  // Appends a segment along `path` with the shortest duration the limits allow (at least
  // `min_duration`; `extra_min_duration` lets a caller impose a slower pace, e.g. TCP speed).
  void append(const KinematicChain& chain, JointPath path, const TrajectoryLimits& limits,
              double extra_min_duration = 0);
  bool empty() const { return segments_.empty(); }
  double duration() const;
  // Holds the last configuration after the end; before the start, the first.
  TrajectorySample sample(double t) const;
  const JointVector& finalConfiguration() const { return segments_.back().path.end(); }
  std::size_t segmentCount() const { return segments_.size(); }
  double segmentDuration(std::size_t i) const { return segments_[i].duration; }

 private:
  struct Segment {
    JointPath path;
    double start = 0, duration = 0;
  };
  std::vector<Segment> segments_;
};

// The shortest duration in which the minimum-jerk traversal of `path` keeps every joint within
// velocity_fraction of its limit and within max_acceleration.
double minimumDuration(const KinematicChain& chain, const JointPath& path,
                       const TrajectoryLimits& limits);

}  // namespace btgc::arm
