#include "runtime/arm/ik.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace btgc::arm {
namespace {

// The 6-D error that moves the tip towards the target: [position; rotation vector], base frame.
Eigen::Matrix<double, 6, 1> poseError(const Eigen::Isometry3d& current,
                                      const Eigen::Isometry3d& target) {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = target.translation() - current.translation();
  const Eigen::AngleAxisd rotation(target.linear() * current.linear().transpose());
  e.tail<3>() = rotation.angle() * rotation.axis();
  return e;
}

struct Attempt {
  JointVector q;
  double position_error = 0;
  double orientation_error = 0;
  int iterations = 0;
  bool converged = false;
};

// One damped-least-squares descent from `q`.
Attempt descend(const KinematicChain& chain, const Eigen::Isometry3d& target, JointVector q,
                const IkOptions& options) {
  const int n = chain.dof();
  const JointVector lower = chain.lowerLimits(), upper = chain.upperLimits();
  const double lambda2 = options.damping * options.damping;
  Jacobian jacobian(6, n);
  Attempt a;
  double best_cost = std::numeric_limits<double>::infinity();
  int stalled = 0;
  for (a.iterations = 0;; ++a.iterations) {
    const Eigen::Isometry3d pose = chain.tipPoseAndJacobian(q, &jacobian);
    Eigen::Matrix<double, 6, 1> e = poseError(pose, target);
    a.position_error = e.head<3>().norm();
    a.orientation_error = e.tail<3>().norm();
    if (a.position_error <= options.position_tolerance &&
        a.orientation_error <= options.orientation_tolerance) {
      a.converged = true;
      break;
    }
    if (a.iterations >= options.max_iterations) break;
    // Stop early when the error stops shrinking: a restart is cheaper than creeping.
    const double cost = a.position_error + 0.1 * a.orientation_error;
    if (cost < best_cost * 0.999) {
      best_cost = cost;
      stalled = 0;
    } else if (++stalled > 15) {
      break;
    }
    // Far targets: move a bounded distance per iteration so linearisation holds.
    if (a.position_error > 0.1) e.head<3>() *= 0.1 / a.position_error;
    if (a.orientation_error > 0.5) e.tail<3>() *= 0.5 / a.orientation_error;

    JointVector dq;
    for (int pass = 0; pass < 2; ++pass) {
      const Eigen::Matrix<double, 6, 6> jjt =
          jacobian * jacobian.transpose() + lambda2 * Eigen::Matrix<double, 6, 6>::Identity();
      dq = jacobian.transpose() * jjt.ldlt().solve(e);
      // A joint on a limit that the step pushes further out contributes nothing after clamping;
      // drop it from the Jacobian so the other joints take up the motion.
      bool dropped = false;
      for (int i = 0; i < n; ++i) {
        if ((q[i] <= lower[i] && dq[i] < 0) || (q[i] >= upper[i] && dq[i] > 0)) {
          if (jacobian.col(i).squaredNorm() > 0) dropped = true;
          jacobian.col(i).setZero();
        }
      }
      if (!dropped) break;
    }
    const double step = dq.cwiseAbs().maxCoeff();
    if (step > options.max_joint_step) dq *= options.max_joint_step / step;
    q = (q + dq).cwiseMax(lower).cwiseMin(upper);
  }
  a.q = std::move(q);
  return a;
}

JointVector randomConfiguration(const KinematicChain& chain, std::mt19937_64& rng) {
  JointVector q(chain.dof());
  for (int i = 0; i < chain.dof(); ++i) {
    const ChainJoint& j = chain.joints()[i];
    // Continuous joints (infinite limits) sample one turn.
    const double lo = std::isfinite(j.lower) ? j.lower : -M_PI;
    const double hi = std::isfinite(j.upper) ? j.upper : M_PI;
    q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

std::string format(const char* pattern, double a, double b) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, pattern, a, b);
  return buffer;
}

}  // namespace

IkResult solveIk(const KinematicChain& chain, const Eigen::Isometry3d& target,
                 const JointVector& seed, const IkOptions& options) {
  IkResult result;
  result.q = chain.clampToLimits(seed);
  const double distance = (target.translation() - chain.reachCentre()).norm();
  if (distance > chain.maxReach()) {
    const Eigen::Isometry3d pose = chain.tipPose(result.q);
    result.position_error = positionError(pose, target);
    result.orientation_error = orientationError(pose, target);
    result.reason = format("target %.2f m from the arm's shoulder, beyond the arm's reach (%.2f m)",
                           distance, chain.maxReach());
    return result;
  }

  std::mt19937_64 rng(options.seed);
  Attempt best;
  best.position_error = std::numeric_limits<double>::infinity();
  JointVector start = result.q;
  for (int attempt = 0; attempt <= options.restarts; ++attempt) {
    if (attempt > 0) start = randomConfiguration(chain, rng);
    Attempt a = descend(chain, target, start, options);
    result.iterations += a.iterations;
    result.attempts = attempt + 1;
    const bool better = a.converged || a.position_error + 0.1 * a.orientation_error <
                                           best.position_error + 0.1 * best.orientation_error;
    if (better) best = std::move(a);
    if (best.converged) break;
  }
  result.ok = best.converged;
  result.q = std::move(best.q);
  result.position_error = best.position_error;
  result.orientation_error = best.orientation_error;
  if (!result.ok) {
    result.reason = format(
        "no joint-limit-respecting solution within tolerance (closest: %.1f mm, %.1f deg away)",
        result.position_error * 1e3, result.orientation_error * 180 / M_PI);
  }
  return result;
}

Eigen::Matrix3d topDownOrientation(double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

double positionError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}

double orientationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

}  // namespace btgc::arm
