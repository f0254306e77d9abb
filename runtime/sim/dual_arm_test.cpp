// Two Pandas facing each other across a table: a bar handed over from one gripper to the other,
// and a crate that two arms lift together and one arm cannot.
#include <doctest/doctest.h>

#include <cmath>

#include "runtime/sim/test_scenes.h"

namespace btgc::sim {
namespace {

using testing::SceneBuilder;

// Panda a at the origin facing +x, panda b at x = 1 m facing -x: the same base-frame posture
// puts their hands at mirrored points of the table between them.
struct TwoArms {
  SceneBuilder b;
  BodyIndex a = 0, bb = 0, table = 0, item = 0;
  std::unique_ptr<World> w;

  void build() { w = testing::buildWorld(b); }
  explicit TwoArms(double apart = 1.0) {
    a = b.robot("panda_a", {0, 0, 0});
    bb = b.robot("panda_b", {apart, 0, 0}, M_PI);
    table = b.fixtureBox("table", {apart, 1.0, 0.04}, {apart / 2, 0, -0.02});
  }
  // Both arms to base-frame (x, z), hand down, over `seconds` (only those given).
  void move(const std::vector<BodyIndex>& robots, double x, double z, double seconds) {
    const Eigen::VectorXd to = testing::handDownAt(x, z);
    std::vector<Eigen::VectorXd> from;
    for (BodyIndex r : robots) from.push_back(w->setpoint(r).q);
    const double dt = 0.01;
    for (double t = dt; t <= seconds + 1e-9; t += dt) {
      for (std::size_t i = 0; i < robots.size(); ++i)
        w->setSetpoint(robots[i], testing::minimumJerk(from[i], to, t, seconds));
      w->advance(dt);
    }
  }
  void grip(BodyIndex robot, bool close) {
    w->setGripperCommand(robot, close ? 0.0 : 0.08);
    w->advance(0.6);
  }
};

TEST_CASE("a handover: the second hand grips the bar where it is, the first lets go") {
  TwoArms s;
  // A 24 cm bar along x, held by a at 8 cm from its middle (its `grasp` keypoint).
  s.item = s.b.box("bar", model::BodyRole::Object, {0.24, 0.04, 0.04}, {0.5, 0, 0.25}, 0.2);
  s.b.keypoint(s.item, "grasp", {-0.08, 0, 0});
  s.build();
  s.w->setJointPositions(s.a, testing::handDownAt(0.42, 0.25));
  s.w->setJointPositions(s.bb, testing::handDownAt(0.42, 0.30));
  s.w->placeInHand(s.a, s.item);
  s.w->settle(0.3);
  const Eigen::Vector3d start = s.w->pose(s.item).translation();
  CHECK(start.x() == doctest::Approx(0.5).epsilon(0.01));
  // b comes down on the bar's other half (8 cm from the middle, on its side) and closes.
  s.move({s.bb}, 0.42, 0.25, 0.8);
  s.grip(s.bb, true);
  CHECK(s.w->heldObject(s.bb) == s.item);
  CHECK(s.w->heldObject(s.a) == s.item);  // two hands on the bar
  s.grip(s.a, false);
  CHECK_FALSE(s.w->heldObject(s.a));
  REQUIRE(s.w->heldObject(s.bb) == s.item);
  CHECK(s.w->holder(s.item) == s.bb);
  // a steps back; b alone holds the bar in place, then carries it up 10 cm.
  s.move({s.a}, 0.35, 0.40, 0.8);
  s.w->settle(0.5);
  CHECK((s.w->pose(s.item).translation() - start).norm() < 0.005);
  s.move({s.bb}, 0.42, 0.35, 1.0);
  s.w->settle(0.3);
  CHECK(s.w->pose(s.item).translation().z() == doctest::Approx(0.35).epsilon(0.02));
  s.grip(s.bb, false);
  CHECK_FALSE(s.w->heldObject(s.bb));
}

TEST_CASE("a hand marked to release when taken lets go the instant the other hand grips") {
  for (bool mirrored : {false, true}) {
  CAPTURE(mirrored);
  TwoArms s;
  if (mirrored) std::swap(s.a, s.bb);
  s.item = s.b.box("bar", model::BodyRole::Object, {0.24, 0.04, 0.04}, {0.5, 0, 0.25}, 0.2);
  s.b.keypoint(s.item, "grasp", {-0.08, 0, 0});
  s.build();
  s.w->setJointPositions(s.a, testing::handDownAt(0.42, 0.25));
  s.w->setJointPositions(s.bb, testing::handDownAt(0.42, 0.30));
  s.w->placeInHand(s.a, s.item);
  s.w->releaseWhenTaken(s.a);
  s.move({s.bb}, 0.42, 0.25, 0.8);
  s.w->setGripperCommand(s.bb, 0);
  bool both = false;
  for (int i = 0; i < 60 && !s.w->heldObject(s.bb); ++i) {
    s.w->advance(0.01);
    both = both || (s.w->heldObject(s.a) && s.w->heldObject(s.bb));
  }
  CHECK(s.w->heldObject(s.bb) == s.item);
  CHECK_FALSE(s.w->heldObject(s.a));
  CHECK_FALSE(both);
  }
}

// A 10 kg crate, 40 cm long, on the table between the arms (1.2 m apart); each grips it 15 cm
// from its middle.
struct CrateLift : TwoArms {
  CrateLift() : TwoArms(1.2) {
    item = b.box("crate", model::BodyRole::Object, {0.40, 0.06, 0.10}, {0.6, 0, 0.05}, 10.0);
    build();
    for (BodyIndex r : {a, bb}) s_above(r);
    w->settle(0.3);
  }
  void s_above(BodyIndex r) { w->setJointPositions(r, testing::handDownAt(0.45, 0.15)); }
  double lowestCorner() const {
    const Eigen::Isometry3d pose = w->pose(item);
    double lowest = 1e9;
    for (double x : {-0.2, 0.2})
      for (double y : {-0.03, 0.03}) lowest = std::min(lowest, (pose * Eigen::Vector3d(x, y, -0.05)).z());
    return lowest;
  }
};

TEST_CASE("two arms lift the crate together; one arm alone cannot") {
  {
    CrateLift s;
    s.move({s.a, s.bb}, 0.45, 0.07, 1.0);
    s.grip(s.a, true);
    s.grip(s.bb, true);
    REQUIRE(s.w->heldObject(s.a) == s.item);
    REQUIRE(s.w->heldObject(s.bb) == s.item);
    s.move({s.a, s.bb}, 0.45, 0.17, 1.5);
    s.w->settle(0.5);
    MESSAGE("two arms: crate bottom at ", s.lowestCorner());
    CHECK(s.lowestCorner() > 0.08);  // lifted 10 cm, level
  }
  {
    CrateLift s;
    s.move({s.a}, 0.45, 0.07, 1.0);
    s.grip(s.a, true);
    REQUIRE(s.w->heldObject(s.a) == s.item);
    s.move({s.a}, 0.45, 0.17, 1.5);
    s.w->settle(0.5);
    const Eigen::VectorXd lag = (s.w->q(s.a) - s.w->setpoint(s.a).q).cwiseAbs();
    MESSAGE("one arm: crate's lowest corner at ", s.lowestCorner(), ", worst joint lag ",
            lag.maxCoeff(), " rad, torques ", s.w->jointTorques(s.a).transpose());
    CHECK(s.lowestCorner() < 0.01);  // the far end stays on the table: not lifted
  }
}

}  // namespace
}  // namespace btgc::sim
