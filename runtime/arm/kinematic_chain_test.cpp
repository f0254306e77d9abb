#include "runtime/arm/kinematic_chain.h"

#include <doctest/doctest.h>

#include <random>

#include "runtime/arm/test_robots.h"

namespace btgc::arm {
namespace {

// Two revolute joints and a prismatic one, with a fixed joint folded in between.
const char* kSmallArm = R"(<?xml version="1.0"?>
<robot name="small">
  <link name="base"/><link name="upper"/><link name="mid"/><link name="fore"/><link name="tcp"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.5"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="mid"/>
    <origin xyz="0.3 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/></joint>
  <joint name="bracket" type="fixed"><parent link="mid"/><child link="fore"/>
    <origin xyz="0.1 0 0" rpy="0 0 1.5707963267948966"/></joint>
  <joint name="slide" type="prismatic"><parent link="fore"/><child link="tcp"/>
    <origin xyz="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.2" effort="10" velocity="0.5"/></joint>
</robot>)";

JointVector randomInLimits(const KinematicChain& chain, std::mt19937_64& rng) {
  JointVector q(chain.dof());
  for (int i = 0; i < chain.dof(); ++i)
    q[i] = std::uniform_real_distribution<double>(chain.joints()[i].lower,
                                                  chain.joints()[i].upper)(rng);
  return q;
}

TEST_CASE("a chain from URDF folds fixed joints and keeps limits") {
  std::string error;
  auto chain = KinematicChain::fromUrdfText(kSmallArm, "base", "tcp", &error);
  REQUIRE_MESSAGE(chain, error);
  CHECK(chain->dof() == 3);
  CHECK(chain->joints()[2].kind == ChainJoint::Kind::Prismatic);
  CHECK(chain->joints()[2].upper == doctest::Approx(0.2));
  CHECK(chain->joints()[1].max_velocity == doctest::Approx(1));

  // shoulder 0, elbow 0, slide 0.1: tcp at (0.4, 0.1, 0.5) because the bracket turns x onto y.
  const Eigen::Isometry3d x = chain->tipPose(Eigen::Vector3d(0, 0, 0.1));
  CHECK((x.translation() - Eigen::Vector3d(0.4, 0.1, 0.5)).norm() < 1e-12);
  // shoulder +90°: everything swings from +x to +y.
  const Eigen::Isometry3d y = chain->tipPose(Eigen::Vector3d(M_PI / 2, 0, 0.1));
  CHECK((y.translation() - Eigen::Vector3d(-0.1, 0.4, 0.5)).norm() < 1e-12);
  // The reach bound covers every configuration.
  std::mt19937_64 rng(7);
  for (int k = 0; k < 200; ++k) {
    const JointVector q = randomInLimits(*chain, rng);
    CHECK((chain->tipPose(q).translation() - chain->reachCentre()).norm() <= chain->maxReach());
  }
}

TEST_CASE("chain errors name the link or joint at fault") {
  std::string error;
  CHECK_FALSE(KinematicChain::fromUrdfText(kSmallArm, "base", "hand", &error));
  CHECK(error.find("'hand'") != std::string::npos);
  CHECK_FALSE(KinematicChain::fromUrdfText(kSmallArm, "tcp", "base", &error));
  CHECK(error.find("not a descendant") != std::string::npos);
  CHECK_FALSE(KinematicChain::fromUrdfText("<robot name='x'><link", "a", "b", &error));
  CHECK(error.find("does not parse") != std::string::npos);
}

TEST_CASE("Panda forward kinematics matches the modified-DH table at random configurations") {
  const KinematicChain chain = testing::pandaChain();
  REQUIRE(chain.dof() == 7);
  std::mt19937_64 rng(2024);
  double worst = 0;
  for (int k = 0; k < 1000; ++k) {
    const JointVector q = randomInLimits(chain, rng);
    const Eigen::Matrix4d diff = chain.tipPose(q).matrix() - testing::pandaMdhTcp(q).matrix();
    worst = std::max(worst, diff.cwiseAbs().maxCoeff());
  }
  CHECK(worst < 1e-9);
  // The ready pose of robot_facts.md: TCP at (0.30689, 0, 0.48688), pointing down.
  JointVector ready(7);
  ready << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;
  const Eigen::Isometry3d x = chain.tipPose(ready);
  CHECK((x.translation() - Eigen::Vector3d(0.30689, 0, 0.48688)).norm() < 1e-5);
  CHECK((x.linear() - Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix()).norm() < 1e-9);
}

TEST_CASE("the geometric Jacobian matches finite differences of forward kinematics") {
  const KinematicChain chain = testing::pandaChain();
  std::mt19937_64 rng(3);
  for (int k = 0; k < 20; ++k) {
    const JointVector q = randomInLimits(chain, rng);
    Jacobian jacobian;
    const Eigen::Isometry3d x = chain.tipPoseAndJacobian(q, &jacobian);
    CHECK((x.matrix() - chain.tipPose(q).matrix()).norm() < 1e-12);
    const double h = 1e-6;
    for (int i = 0; i < chain.dof(); ++i) {
      JointVector qh = q;
      qh[i] += h;
      const Eigen::Isometry3d xh = chain.tipPose(qh);
      const Eigen::Vector3d v = (xh.translation() - x.translation()) / h;
      const Eigen::AngleAxisd w(xh.linear() * x.linear().transpose());
      CHECK((v - jacobian.col(i).head<3>()).norm() < 1e-5);
      CHECK((w.angle() / h * w.axis() - jacobian.col(i).tail<3>()).norm() < 1e-5);
    }
  }
}

}  // namespace
}  // namespace btgc::arm
