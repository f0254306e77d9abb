#include "runtime/arm/trajectory.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>

namespace btgc::arm {
namespace {

// Minimum-jerk time scaling and its derivatives in τ.
double minJerk(double tau) { return tau * tau * tau * (10 + tau * (-15 + 6 * tau)); }
double minJerkRate(double tau) { return 30 * tau * tau * (1 - tau) * (1 - tau); }
double minJerkAccel(double tau) { return 60 * tau * (1 - tau) * (1 - 2 * tau); }
// Their peaks over τ in [0, 1].
constexpr double kPeakRate = 1.875;
constexpr double kPeakAccel = 5.773502691896258;  // 10 / sqrt(3)

}  // namespace

JointPath::JointPath(std::vector<JointVector> knots) : knots_(std::move(knots)) {
  if (knots_.empty()) throw std::invalid_argument("a joint path needs at least one knot");
}

void JointPath::piece(double s, double* u, int* k, JointVector* m0, JointVector* m1) const {
  const int pieces = static_cast<int>(knots_.size()) - 1;
  const double x = std::clamp(s, 0.0, 1.0) * pieces;
  *k = std::min(static_cast<int>(x), pieces - 1);
  *u = x - *k;
  const int i = *k;
  // Catmull-Rom tangents; one-sided at the ends. Two knots: both tangents = the chord (a line).
  *m0 = i == 0 ? JointVector(knots_[1] - knots_[0])
               : JointVector(0.5 * (knots_[i + 1] - knots_[i - 1]));
  *m1 = i + 1 == pieces ? JointVector(knots_[i + 1] - knots_[i])
                        : JointVector(0.5 * (knots_[i + 2] - knots_[i]));
}

JointVector JointPath::position(double s) const {
  if (knots_.size() == 1) return knots_[0];
  double u;
  int k;
  JointVector m0, m1;
  piece(s, &u, &k, &m0, &m1);
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * knots_[k] + (u3 - 2 * u2 + u) * m0 +
         (-2 * u3 + 3 * u2) * knots_[k + 1] + (u3 - u2) * m1;
}

JointVector JointPath::derivative(double s) const {
  if (knots_.size() == 1) return JointVector::Zero(knots_[0].size());
  double u;
  int k;
  JointVector m0, m1;
  piece(s, &u, &k, &m0, &m1);
  const double u2 = u * u, pieces = static_cast<double>(knots_.size() - 1);
  return pieces * ((6 * u2 - 6 * u) * knots_[k] + (3 * u2 - 4 * u + 1) * m0 +
                   (-6 * u2 + 6 * u) * knots_[k + 1] + (3 * u2 - 2 * u) * m1);
}

JointVector JointPath::secondDerivative(double s) const {
  if (knots_.size() == 1) return JointVector::Zero(knots_[0].size());
  double u;
  int k;
  JointVector m0, m1;
  piece(s, &u, &k, &m0, &m1);
  const double pieces = static_cast<double>(knots_.size() - 1);
  return pieces * pieces *
         ((12 * u - 6) * knots_[k] + (6 * u - 4) * m0 + (-12 * u + 6) * knots_[k + 1] +
          (6 * u - 2) * m1);
}

double minimumDuration(const KinematicChain& chain, const JointPath& path,
                       const TrajectoryLimits& limits) {
  // Peaks of |dq/ds| and |d²q/ds²| per joint, sampled densely along the path (exact for a line).
  const int n = chain.dof();
  JointVector d1 = JointVector::Zero(n), d2 = JointVector::Zero(n);
  const int samples = path.knots().size() <= 2 ? 1 : 16 * static_cast<int>(path.knots().size());
  for (int k = 0; k <= samples; ++k) {
    const double s = static_cast<double>(k) / samples;
    d1 = d1.cwiseMax(path.derivative(s).cwiseAbs());
    d2 = d2.cwiseMax(path.secondDerivative(s).cwiseAbs());
  }
  double duration = limits.min_duration;
  for (int i = 0; i < n; ++i) {
    const double vmax = limits.velocity_fraction * chain.joints()[i].max_velocity;
    // |q̇| = |q'| ṡ ≤ |q'| 1.875 / T.
    duration = std::max(duration, kPeakRate * d1[i] / vmax);
    // |q̈| ≤ |q''| ṡ² + |q'| |s̈| ≤ (|q''| 1.875² + |q'| 5.77) / T².
    const double a = d2[i] * kPeakRate * kPeakRate + d1[i] * kPeakAccel;
    duration = std::max(duration, std::sqrt(a / limits.max_acceleration));
  }
  return duration;
}

void JointTrajectory::append(const KinematicChain& chain, JointPath path,
                             const TrajectoryLimits& limits, double extra_min_duration) {
  const double duration = std::max(minimumDuration(chain, path, limits), extra_min_duration);
  const double start = this->duration();
  segments_.push_back(Segment{std::move(path), start, duration});
}

double JointTrajectory::duration() const {
  return segments_.empty() ? 0.0 : segments_.back().start + segments_.back().duration;
}

TrajectorySample JointTrajectory::sample(double t) const {
  assert(!segments_.empty());
  // The last segment that has started (segments are few: a linear scan is fine).
  std::size_t i = 0;
  while (i + 1 < segments_.size() && t >= segments_[i + 1].start) ++i;
  const Segment& seg = segments_[i];
  const double tau = std::clamp((t - seg.start) / seg.duration, 0.0, 1.0);
  const double s = minJerk(tau);
  const double sdot = minJerkRate(tau) / seg.duration;
  const double sddot = minJerkAccel(tau) / (seg.duration * seg.duration);
  TrajectorySample out;
  out.q = seg.path.position(s);
  const JointVector d1 = seg.path.derivative(s);
  out.qdot = d1 * sdot;
  out.qddot = seg.path.secondDerivative(s) * sdot * sdot + d1 * sddot;
  return out;
}

}  // namespace btgc::arm
