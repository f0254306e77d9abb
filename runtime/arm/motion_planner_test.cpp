#include "runtime/arm/motion_planner.h"

#include <doctest/doctest.h>

#include "runtime/arm/test_robots.h"

namespace btgc::arm {
namespace {

JointVector readyPose() {
  JointVector q(7);
  q << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;
  return q;
}

Eigen::Isometry3d topDown(double x, double y, double z, double yaw = 0) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = topDownOrientation(yaw);
  p.translation() = Eigen::Vector3d(x, y, z);
  return p;
}

TEST_CASE("a straight-line descent keeps the hand on the vertical line") {
  const KinematicChain chain = testing::pandaChain();
  const IkResult above = solveIk(chain, topDown(0.45, -0.1, 0.12), readyPose());
  REQUIRE(above.ok);
  const MotionPlan plan = planStraightLine(chain, above.q, topDown(0.45, -0.1, 0.02));
  REQUIRE_MESSAGE(plan.ok, plan.reason);
  CHECK(plan.straight_line);
  double worst_lateral = 0, worst_tilt = 0, previous_z = 1;
  bool monotone = true;
  const double T = plan.trajectory.duration();
  for (int k = 0; k <= 200; ++k) {
    const Eigen::Isometry3d x = chain.tipPose(plan.trajectory.sample(T * k / 200).q);
    worst_lateral =
        std::max(worst_lateral, (x.translation().head<2>() - Eigen::Vector2d(0.45, -0.1)).norm());
    worst_tilt = std::max(worst_tilt, (x.linear().col(2) + Eigen::Vector3d::UnitZ()).norm());
    if (x.translation().z() > previous_z + 1e-6) monotone = false;
    previous_z = x.translation().z();
  }
  CHECK(worst_lateral < 1e-3);  // between waypoints the spline stays within a millimetre
  CHECK(worst_tilt < 0.02);
  CHECK(monotone);
  const Eigen::Isometry3d end = chain.tipPose(plan.trajectory.finalConfiguration());
  CHECK(positionError(end, plan.target) < 1e-3);
  // Paced by the hand speed: 10 cm at 0.25 m/s peak takes 1.875 * 0.1 / 0.25 = 0.75 s (less the
  // IK tolerance at the start).
  CHECK(T > 0.74);
}

TEST_CASE("a reach to an unreachable point fails with the IK reason") {
  const KinematicChain chain = testing::pandaChain();
  const MotionPlan plan = planReach(chain, readyPose(), topDown(1.3, 0, 0.2));
  CHECK_FALSE(plan.ok);
  CHECK(plan.reason.find("beyond the arm's reach") != std::string::npos);
}

TEST_CASE("a line that leaves the workspace says how far along it could be planned") {
  // From 45 cm out to 1.3 m: a Panda reaches about 85 cm, so a little under half the line plans.
  const KinematicChain chain = testing::pandaChain();
  const IkResult start = solveIk(chain, topDown(0.45, 0, 0.2), readyPose());
  REQUIRE(start.ok);
  const MotionPlan far = planStraightLine(chain, start.q, topDown(1.3, 0, 0.2));
  CHECK_FALSE(far.ok);
  CHECK(far.feasible_fraction > 0.2);
  CHECK(far.feasible_fraction < 0.6);
  const MotionPlan near = planStraightLine(chain, start.q, topDown(0.55, 0, 0.2));
  REQUIRE(near.ok);
  CHECK(near.feasible_fraction == 1);
}

TEST_CASE("a reach across the workspace moves the hand between two top-down poses") {
  const KinematicChain chain = testing::pandaChain();
  const IkResult start = solveIk(chain, topDown(0.45, -0.25, 0.15), readyPose());
  REQUIRE(start.ok);
  const MotionPlan plan = planReach(chain, start.q, topDown(0.45, 0.25, 0.15, M_PI / 2));
  REQUIRE_MESSAGE(plan.ok, plan.reason);
  const Eigen::Isometry3d end = chain.tipPose(plan.trajectory.finalConfiguration());
  CHECK(positionError(end, plan.target) < 1e-3);
  CHECK(orientationError(end, plan.target) < M_PI / 180);
  CHECK(chain.withinLimits(plan.trajectory.finalConfiguration()));
}

}  // namespace
}  // namespace btgc::arm
