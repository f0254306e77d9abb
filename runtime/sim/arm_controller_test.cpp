#include "runtime/sim/arm_controller.h"

#include <doctest/doctest.h>

#include "runtime/sim/test_scenes.h"

namespace btgc::sim {
namespace {

using testing::SceneBuilder;

TEST_CASE("the controller holds a pose under gravity") {
  SceneBuilder b;
  BodyIndex panda = b.robot("panda", {0, 0, 0});
  auto w = testing::buildWorld(b);
  Eigen::VectorXd q = testing::handDownAt(0.55, 0.25);
  w->setJointPositions(panda, q);
  Eigen::Vector3d tcp = w->tcpPose(panda).translation();
  w->settle(2.0);
  CHECK((w->q(panda) - q).cwiseAbs().maxCoeff() < 1e-3);
  CHECK((w->tcpPose(panda).translation() - tcp).norm() < 1e-3);
  CHECK(w->qdot(panda).norm() < 1e-3);
  // Holding still takes torque at the shoulder but stays inside the limits.
  Eigen::VectorXd tau = w->jointTorques(panda);
  CHECK(std::abs(tau[1]) > 5);
  for (int i = 0; i < 7; ++i) CHECK(std::abs(tau[i]) < w->jointLimits(panda)[i].max_effort);
}

TEST_CASE("the controller tracks a joint trajectory") {
  SceneBuilder b;
  BodyIndex panda = b.robot("panda", {0, 0, 0});
  auto w = testing::buildWorld(b);
  Eigen::VectorXd from = testing::readyPose(), to = testing::handDownAt(0.5, 0.3);
  to[0] = 0.6;
  w->setJointPositions(panda, from);
  double worst = 0;
  const double duration = 1.5, dt = 0.01;
  for (double t = dt; t <= duration + 1e-9; t += dt) {
    double s = t / duration, blend = s * s * s * (10 - 15 * s + 6 * s * s);  // minimum jerk
    double rate = 30 * s * s * (1 - s) * (1 - s) / duration;
    w->setSetpoint(panda, {from + blend * (to - from), rate * (to - from), {}});
    w->advance(dt);
    worst = std::max(worst, (w->q(panda) - w->setpoint(panda).q).cwiseAbs().maxCoeff());
  }
  w->settle(0.5);
  CHECK(worst < 0.02);
  CHECK((w->q(panda) - to).cwiseAbs().maxCoeff() < 1e-3);
}

// Lifts a box held 0.6 m out in front of the robot by 10 cm over 2 s.
struct LiftResult {
  double rise = 0;          // how far the TCP rose
  double peak_shoulder = 0; // the largest |torque| at joint 2
};
LiftResult liftHeldBox(double mass) {
  SceneBuilder b;
  BodyIndex panda = b.robot("panda", {0, 0, 0});
  BodyIndex box = b.box("load", model::BodyRole::Object, {0.06, 0.06, 0.06}, {-1, -1, 0.03}, mass);
  auto w = testing::buildWorld(b);
  Eigen::VectorXd low = testing::handDownAt(0.6, 0.25), high = testing::handDownAt(0.6, 0.35);
  w->setJointPositions(panda, low);
  w->placeInHand(panda, box);
  REQUIRE(w->heldObject(panda) == box);
  LiftResult result;
  double z0 = w->tcpPose(panda).translation().z();
  const double duration = 2.0, dt = 0.01;
  for (double t = dt; t <= duration + 1e-9; t += dt) {
    double s = t / duration, blend = s * s * s * (10 - 15 * s + 6 * s * s);
    double rate = 30 * s * s * (1 - s) * (1 - s) / duration;
    w->setSetpoint(panda, {low + blend * (high - low), rate * (high - low), {}});
    w->advance(dt);
    result.peak_shoulder = std::max(result.peak_shoulder, std::abs(w->jointTorques(panda)[1]));
  }
  w->settle(1.0);
  result.peak_shoulder = std::max(result.peak_shoulder, std::abs(w->jointTorques(panda)[1]));
  result.rise = w->tcpPose(panda).translation().z() - z0;
  return result;
}

TEST_CASE("one arm lifts 1 kg at 0.6 m but not 15 kg: joint 2 saturates") {
  LiftResult light = liftHeldBox(1.0);
  CHECK(light.rise == doctest::Approx(0.10).epsilon(0.05));
  CHECK(light.peak_shoulder < 87);
  LiftResult heavy = liftHeldBox(15.0);
  CHECK(heavy.rise < 0.0);
  CHECK(heavy.peak_shoulder == doctest::Approx(87));
}

}  // namespace
}  // namespace btgc::sim

namespace btgc::sim {
namespace {

TEST_CASE("setpoints beyond the joint limits are held at the limits") {
  testing::SceneBuilder b;
  BodyIndex panda = b.robot("panda", {0, 0, 0});
  auto w = testing::buildWorld(b);
  w->setJointPositions(panda, testing::readyPose());
  Eigen::VectorXd beyond = testing::readyPose();
  beyond[3] = 0.5;   // joint 4 tops out at -0.0698 rad
  beyond[0] = -4.0;  // joint 1 bottoms out at -2.8973 rad
  const double duration = 3.0, dt = 0.01;
  Eigen::VectorXd from = testing::readyPose();
  for (double t = dt; t <= duration + 1e-9; t += dt) {
    w->setSetpoint(panda, testing::minimumJerk(from, beyond, t, duration));
    w->advance(dt);
  }
  w->settle(0.5);
  const auto& limits = w->jointLimits(panda);
  CHECK(w->q(panda)[3] == doctest::Approx(limits[3].upper).epsilon(1e-3));
  CHECK(w->q(panda)[0] == doctest::Approx(limits[0].lower).epsilon(1e-3));
  CHECK(w->setpoint(panda).q[3] == limits[3].upper);
}

}  // namespace
}  // namespace btgc::sim
