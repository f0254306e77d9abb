#include "runtime/arm/ik.h"

#include <doctest/doctest.h>

#include <random>

#include "runtime/arm/test_robots.h"

namespace btgc::arm {
namespace {

constexpr double kDeg = M_PI / 180;

JointVector randomInLimits(const KinematicChain& chain, std::mt19937_64& rng) {
  JointVector q(chain.dof());
  for (int i = 0; i < chain.dof(); ++i)
    q[i] = std::uniform_real_distribution<double>(chain.joints()[i].lower,
                                                  chain.joints()[i].upper)(rng);
  return q;
}

JointVector readyPose() {
  JointVector q(7);
  q << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;
  return q;
}

TEST_CASE("IK reaches 100 random reachable Panda targets within 1 mm / 1 deg, inside the limits") {
  const KinematicChain chain = testing::pandaChain();
  std::mt19937_64 rng(11);
  int reached = 0;
  for (int k = 0; k < 100; ++k) {
    // Reachable by construction: the pose of a random in-limit configuration.
    const Eigen::Isometry3d target = chain.tipPose(randomInLimits(chain, rng));
    IkOptions options;
    options.seed = k;
    const IkResult r = solveIk(chain, target, readyPose(), options);
    if (!r.ok) continue;
    ++reached;
    const Eigen::Isometry3d got = chain.tipPose(r.q);
    CHECK(positionError(got, target) < 1e-3);
    CHECK(orientationError(got, target) < 1 * kDeg);
    CHECK(chain.withinLimits(r.q));
  }
  CHECK(reached == 100);
}

TEST_CASE("a warm-started IK solve follows a path with small joint changes") {
  const KinematicChain chain = testing::pandaChain();
  JointVector q = readyPose();
  const Eigen::Isometry3d start = chain.tipPose(q);
  for (int k = 1; k <= 20; ++k) {
    Eigen::Isometry3d target = start;
    target.translation() += Eigen::Vector3d(0.005 * k, 0.003 * k, -0.004 * k);
    const IkResult r = solveIk(chain, target, q);
    REQUIRE(r.ok);
    CHECK(r.attempts == 1);
    CHECK((r.q - q).cwiseAbs().maxCoeff() < 0.1);
    q = r.q;
  }
}

TEST_CASE("top-down grasp orientations are reachable over the table") {
  const KinematicChain chain = testing::pandaChain();
  for (double yaw : {0.0, M_PI / 2, -M_PI / 4}) {
    for (double x : {0.35, 0.45, 0.6}) {
      for (double y : {-0.2, 0.0, 0.2}) {
        Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
        target.linear() = topDownOrientation(yaw);
        target.translation() = Eigen::Vector3d(x, y, 0.02);
        const IkResult r = solveIk(chain, target, readyPose());
        CHECK_MESSAGE(r.ok, "x=" << x << " y=" << y << " yaw=" << yaw << ": " << r.reason);
        // The hand points down: tool z is world −z.
        CHECK((chain.tipPose(r.q).linear().col(2) + Eigen::Vector3d::UnitZ()).norm() < 1e-3);
      }
    }
  }
}

TEST_CASE("an unreachable target fails at once with the distance as the reason") {
  const KinematicChain chain = testing::pandaChain();
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(1.2, 0.3, 0.4);
  const IkResult r = solveIk(chain, far, readyPose());
  CHECK_FALSE(r.ok);
  CHECK(r.iterations == 0);
  CHECK(r.reason.find("beyond the arm's reach") != std::string::npos);
  CHECK(r.reason.find("1.24 m") != std::string::npos);  // from the shoulder at z = 0.333
}

TEST_CASE("a target inside the reach sphere but outside the joint limits names the limits") {
  const KinematicChain chain = testing::pandaChain();
  // Straight down under the base, pointing up: inside the reach bound, no in-limit solution.
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() = Eigen::Vector3d(0.0, 0.0, -0.3);
  const IkResult r = solveIk(chain, target, readyPose());
  CHECK_FALSE(r.ok);
  CHECK(r.reason.find("no joint-limit-respecting solution") != std::string::npos);
  CHECK(chain.withinLimits(r.q));
}

TEST_CASE("IK is deterministic for a seed") {
  const KinematicChain chain = testing::pandaChain();
  std::mt19937_64 rng(5);
  const Eigen::Isometry3d target = chain.tipPose(randomInLimits(chain, rng));
  JointVector far(7);
  far << 2.5, 1.5, -2.5, -0.2, 2.5, 3.5, -2.5;
  const IkResult a = solveIk(chain, target, far), b = solveIk(chain, target, far);
  CHECK(a.ok == b.ok);
  CHECK((a.q - b.q).norm() == 0);
}

}  // namespace
}  // namespace btgc::arm
