// Assisted grasping through the World: the weld engages only when the gripper closes around an
// object between its fingers, and releases when the gripper opens.
#include <doctest/doctest.h>

#include "runtime/sim/test_scenes.h"

namespace btgc::sim {
namespace {

using testing::SceneBuilder;

// A Panda with its hand pointing down at (0.5, 0, 0.25) and a pedestal whose top is 2 cm below
// the TCP, so a 4 cm block on it sits centred between the open fingers.
struct GraspScene {
  SceneBuilder b;
  BodyIndex panda = 0, pedestal = 0, block = 0;
  std::unique_ptr<World> w;
  Eigen::VectorXd q;

  explicit GraspScene(const model::Vec3& block_offset = {0, 0, 0}, double block_edge = 0.04) {
    panda = b.robot("panda", {0, 0, 0});
    pedestal = b.fixtureBox("pedestal", {0.2, 0.2, 0.1}, {0.5, 0, 0.25 - 0.02 - 0.05});
    double z = 0.25 - 0.02 + block_edge / 2;
    block = b.block("block", {0.5 + block_offset[0], block_offset[1], z + block_offset[2]}, 0.1,
                    block_edge);
    w = testing::buildWorld(b);
    q = testing::handDownAt(0.5, 0.25);
    w->setJointPositions(panda, q);
    w->settle(0.2);
  }

  // Moves the arm by `dq` over `duration` seconds (linear in joint space).
  void move(const Eigen::VectorXd& dq, double duration) {
    Eigen::VectorXd from = w->setpoint(panda).q;
    const double dt = 0.01;
    for (double t = dt; t <= duration + 1e-9; t += dt) {
      w->setSetpoint(panda, {from + (t / duration) * dq, dq / duration, {}});
      w->advance(dt);
    }
    w->settle(0.3);
  }
};

Eigen::VectorXd liftDelta() {
  // Raising the TCP by 15 cm at the same x.
  return testing::handDownAt(0.5, 0.40) - testing::handDownAt(0.5, 0.25);
}

TEST_CASE("closing around a block welds it, lifting carries it, opening drops it") {
  GraspScene s;
  CHECK_FALSE(s.w->heldObject(s.panda));
  s.w->setGripperCommand(s.panda, 0.0);
  s.w->advance(0.5);
  REQUIRE(s.w->heldObject(s.panda) == s.block);
  CHECK(s.w->holder(s.block) == s.panda);
  CHECK(s.w->gripperWidth(s.panda) == doctest::Approx(0.04).epsilon(0.05));

  s.move(liftDelta(), 1.0);
  CHECK(s.w->pose(s.block).translation().z() == doctest::Approx(0.40).epsilon(0.01));
  for (const Contact& c : s.w->contacts(s.block)) CHECK(c.other != s.pedestal);

  s.w->setGripperCommand(s.panda, 0.08);
  s.w->advance(0.05);
  CHECK_FALSE(s.w->heldObject(s.panda));
  s.w->advance(1.0);
  // Dropped from 15 cm, it lands back on the pedestal.
  CHECK(s.w->pose(s.block).translation().z() == doctest::Approx(0.25).epsilon(0.01));
}

TEST_CASE("a held object keeps its pose relative to the hand while the arm moves") {
  GraspScene s;
  s.w->setGripperCommand(s.panda, 0.0);
  s.w->advance(0.5);
  REQUIRE(s.w->heldObject(s.panda) == s.block);
  s.move(liftDelta(), 0.8);
  Eigen::Isometry3d relative = s.w->tcpPose(s.panda).inverse() * s.w->pose(s.block);
  Eigen::VectorXd turn = Eigen::VectorXd::Zero(7);
  turn[0] = 0.8;
  turn[6] = -0.5;
  s.move(turn, 1.0);
  Eigen::Isometry3d after = s.w->tcpPose(s.panda).inverse() * s.w->pose(s.block);
  CHECK((after.matrix() - relative.matrix()).cwiseAbs().maxCoeff() < 1e-4);
  CHECK(s.w->pose(s.block).translation().y() > 0.2);  // it went round with joint 1
}

TEST_CASE("closing with nothing between the fingers grasps nothing") {
  GraspScene s({0.0, 0.15, 0});  // the block sits 15 cm to the side
  s.w->setGripperCommand(s.panda, 0.0);
  s.w->advance(0.5);
  CHECK_FALSE(s.w->heldObject(s.panda));
  CHECK(s.w->gripperWidth(s.panda) < 1e-3);
}

TEST_CASE("a block wider than the opening is not grasped") {
  GraspScene s({0, 0, 0}, 0.09);  // 9 cm: the Panda hand opens 8 cm
  s.w->setGripperCommand(s.panda, 0.0);
  s.w->advance(0.5);
  CHECK_FALSE(s.w->heldObject(s.panda));
}

TEST_CASE("fingers that were already closed do not grasp what the hand is pushed into") {
  GraspScene s;
  s.w->setGripperCommand(s.panda, 0.0);  // closes on the block ...
  s.w->advance(0.5);
  s.w->setGripperCommand(s.panda, 0.08);  // ... opens: released
  s.w->advance(0.3);
  CHECK_FALSE(s.w->heldObject(s.panda));
  // Closed far away, then the block is put between the closed fingers.
  s.w->setObjectPose(s.block, Eigen::Isometry3d(Eigen::Translation3d(1.5, 0, 0.5)));
  s.w->setGripperCommand(s.panda, 0.0);
  s.w->advance(0.5);
  CHECK_FALSE(s.w->heldObject(s.panda));
  Eigen::Isometry3d between = s.w->tcpPose(s.panda);
  between.linear().setIdentity();
  s.w->setObjectPose(s.block, between);
  s.w->advance(0.05);
  CHECK_FALSE(s.w->heldObject(s.panda));
}

TEST_CASE("placeInHand welds an object for a trial that starts with it held") {
  GraspScene s({0.3, 0.3, 0});
  s.w->placeInHand(s.panda, s.block);
  CHECK(s.w->heldObject(s.panda) == s.block);
  Eigen::Vector3d offset = s.w->pose(s.block).translation() - s.w->tcpPose(s.panda).translation();
  CHECK(offset.norm() < 1e-9);
  CHECK(s.w->gripperWidth(s.panda) == doctest::Approx(0.04).epsilon(0.01));
  s.w->settle(0.5);
  CHECK(s.w->heldObject(s.panda) == s.block);  // still held: the command matches its width
  // Teleporting the arm carries the held object along.
  s.w->setJointPositions(s.panda, testing::readyPose());
  CHECK((s.w->pose(s.block).translation() - s.w->tcpPose(s.panda).translation()).norm() < 1e-9);
}

}  // namespace
}  // namespace btgc::sim
