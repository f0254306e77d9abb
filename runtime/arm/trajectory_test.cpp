#include "runtime/arm/trajectory.h"

#include <doctest/doctest.h>

#include "runtime/arm/test_robots.h"

namespace btgc::arm {
namespace {

JointVector joints(std::initializer_list<double> v) {
  JointVector q(v.size());
  int i = 0;
  for (double x : v) q[i++] = x;
  return q;
}

// Samples the trajectory finely and returns the largest velocity ratio to the limit, the largest
// velocity jump between neighbouring samples, and the largest mismatch between q̇ and the finite
// difference of q.
struct Scan {
  double velocity_ratio = 0, velocity_jump = 0, derivative_mismatch = 0;
};
Scan scan(const KinematicChain& chain, const JointTrajectory& t) {
  Scan s;
  const double dt = 1e-4;
  TrajectorySample prev = t.sample(0);
  for (double time = dt; time <= t.duration() + 0.05; time += dt) {
    const TrajectorySample cur = t.sample(time);
    for (int i = 0; i < chain.dof(); ++i)
      s.velocity_ratio =
          std::max(s.velocity_ratio, std::abs(cur.qdot[i]) / chain.joints()[i].max_velocity);
    s.velocity_jump = std::max(s.velocity_jump, (cur.qdot - prev.qdot).cwiseAbs().maxCoeff());
    const JointVector fd = (cur.q - prev.q) / dt;
    s.derivative_mismatch =
        std::max(s.derivative_mismatch, (fd - 0.5 * (cur.qdot + prev.qdot)).cwiseAbs().maxCoeff());
    prev = cur;
  }
  return s;
}

TEST_CASE("a joint-space move is minimum-jerk: rest to rest, within the velocity limits") {
  const KinematicChain chain = testing::pandaChain();
  const JointVector a = joints({0, -0.8, 0, -2.4, 0, 1.6, 0.8});
  const JointVector b = joints({1.2, -0.2, 0.4, -1.5, -0.6, 2.2, -0.4});
  JointTrajectory t;
  TrajectoryLimits limits;
  t.append(chain, JointPath({a, b}), limits);
  CHECK((t.sample(0).q - a).norm() < 1e-12);
  CHECK((t.sample(t.duration()).q - b).norm() < 1e-12);
  CHECK(t.sample(0).qdot.norm() < 1e-12);
  CHECK(t.sample(t.duration()).qdot.norm() < 1e-12);
  // Halfway in time is halfway in joint space (the timing is symmetric).
  CHECK((t.sample(t.duration() / 2).q - 0.5 * (a + b)).norm() < 1e-12);
  const Scan s = scan(chain, t);
  CHECK(s.velocity_ratio <= limits.velocity_fraction + 1e-9);
  CHECK(s.velocity_ratio > 0.9 * limits.velocity_fraction);  // as fast as allowed, not slower
  CHECK(s.derivative_mismatch < 1e-3);
}

TEST_CASE("a spline segment through many knots has continuous velocity across knots and segments") {
  const KinematicChain chain = testing::pandaChain();
  std::vector<JointVector> knots;
  for (int k = 0; k <= 10; ++k) {
    const double s = k / 10.0;
    knots.push_back(joints(
        {0.5 * s, -0.8 + 0.3 * std::sin(3 * s), 0.1 * s, -2.4 + 0.5 * s * s, 0, 1.6, 0.8 - s}));
  }
  JointTrajectory t;
  TrajectoryLimits limits;
  t.append(chain, JointPath(knots), limits);
  t.append(chain, JointPath({knots.back(), knots.front()}), limits);
  REQUIRE(t.segmentCount() == 2);
  // Passes through every knot.
  const JointPath path(knots);
  for (int k = 0; k <= 10; ++k) CHECK((path.position(k / 10.0) - knots[k]).norm() < 1e-12);
  const Scan s = scan(chain, t);
  CHECK(s.velocity_ratio <= limits.velocity_fraction + 1e-3);
  CHECK(s.velocity_jump < 1e-3);  // no jump at knots nor at the segment boundary
  CHECK(s.derivative_mismatch < 1e-3);
  CHECK(t.sample(t.segmentDuration(0)).qdot.norm() < 1e-9);  // rest between segments
}

TEST_CASE("a tiny move still takes the minimum duration and a pace can slow a segment") {
  const KinematicChain chain = testing::pandaChain();
  const JointVector a = joints({0, -0.8, 0, -2.4, 0, 1.6, 0.8});
  JointTrajectory t;
  TrajectoryLimits limits;
  t.append(chain, JointPath({a, a}), limits);
  CHECK(t.duration() == doctest::Approx(limits.min_duration));
  t.append(chain, JointPath({a, a}), limits, 2.0);
  CHECK(t.duration() == doctest::Approx(limits.min_duration + 2.0));
}

}  // namespace
}  // namespace btgc::arm
