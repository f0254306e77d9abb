// Inverse kinematics for a 6-D pose target: damped least squares on the chain's geometric
// Jacobian, with joint limits enforced by clamping (and by dropping a joint that sits on a limit
// and is pushed further out of the step), warm-started from the current configuration, then a
// few seeded random restarts. See docs/decisions/007-ik-and-trajectories.md.
#pragma once

#include <cstdint>
#include <string>

#include "runtime/arm/kinematic_chain.h"

namespace btgc::arm {

struct IkOptions {
  double damping = 0.02;                // λ of (J Jᵀ + λ² I)
  double position_tolerance = 1e-4;     // m
  double orientation_tolerance = 1e-3;  // rad
  int max_iterations = 150;             // per attempt
  int restarts = 12;                    // random restarts after the warm start fails
  double max_joint_step = 0.25;         // rad (or m) per iteration, so far targets do not overshoot
  std::uint64_t seed = 1;               // the restarts' random source; same seed, same answer
};

struct IkResult {
  bool ok = false;
  JointVector q;                 // the solution, or the closest configuration found
  double position_error = 0;     // m, at q
  double orientation_error = 0;  // rad, at q
  int iterations = 0;            // total over all attempts
  int attempts = 0;              // 1 = the warm start was enough
  std::string reason;            // empty when ok; otherwise a sentence for the user
};

// Solves tipPose(q) = target (base frame) within the tolerances and the joint limits.
// `seed` is the starting configuration (clamped to the limits first).
IkResult solveIk(const KinematicChain& chain, const Eigen::Isometry3d& target,
                 const JointVector& seed, const IkOptions& options = {});

// The orientation of a hand pointing straight down (tool z = world -z), turned by `yaw` about
// world z; yaw 0 puts the tool x axis along world +x.
Eigen::Matrix3d topDownOrientation(double yaw);

// Position (m) and orientation (rad) distance between two poses.
double positionError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);
double orientationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);

}  // namespace btgc::arm
