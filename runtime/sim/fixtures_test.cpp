// Articulated fixtures (stdlib/robots/fixtures/*.urdf), handle grips and switches in the World.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "runtime/sim/test_scenes.h"

namespace btgc::sim {
namespace {

using testing::SceneBuilder;

// A Panda at the origin, the table's top at z = 0 and the cabinet on it, its door (hinged at
// y = -0.2) facing the robot at x = 0.45 .. 0.47.
struct CabinetScene {
  SceneBuilder b;
  BodyIndex panda = 0, table = 0, cabinet = 0, block = 0;
  std::unique_ptr<World> w;

  explicit CabinetScene(bool with_block = false) {
    panda = b.robot("panda", {0, 0, 0});
    table = b.table();
    cabinet = b.urdfFixture("cabinet", "cabinet.urdf", {0.62, 0, 0});
    if (with_block) block = b.block("block", {0.3, 0.3, 0.02});
    w = testing::buildWorld(b);
  }

  // Moves the arm's TCP (hand down) along a straight line in `steps` of 1 cm per 0.05 s.
  void moveHand(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double seconds) {
    const double dt = 0.01;
    Eigen::VectorXd previous = testing::handDownAbove(from.x(), from.y(), from.z());
    for (double t = dt; t <= seconds + 1e-9; t += dt) {
      double s = t / seconds;
      Eigen::Vector3d p = (1 - s) * from + s * to;
      Eigen::VectorXd q = testing::handDownAbove(p.x(), p.y(), p.z());
      w->setSetpoint(panda, {q, (q - previous) / dt, {}});
      previous = q;
      w->advance(dt);
    }
    w->settle(0.3);
  }
};

TEST_CASE("a cabinet from URDF: a closed door on its hinge, an interior, keypoint links") {
  CabinetScene s;
  auto joint = s.w->articulation(s.cabinet);
  REQUIRE(joint);
  CHECK(joint->joint == "door_hinge");
  CHECK(joint->revolute);
  CHECK(joint->position == doctest::Approx(0));
  CHECK(joint->upper == doctest::Approx(1.92));
  CHECK(joint->axis.z() == doctest::Approx(1));
  CHECK(joint->origin.x() == doctest::Approx(0.46));
  CHECK(joint->origin.y() == doctest::Approx(-0.2));
  auto handle = s.w->linkPose(s.cabinet, "handle");
  REQUIRE(handle);
  CHECK(handle->translation().x() == doctest::Approx(0.43));
  CHECK(handle->translation().y() == doctest::Approx(0.16));
  CHECK(handle->translation().z() == doctest::Approx(0.33));
  auto inside = s.w->interior(s.cabinet);
  REQUIRE(inside);
  CHECK(inside->pose.translation().x() == doctest::Approx(0.61));
  CHECK(inside->half_extents.z() == doctest::Approx(0.2));
  CHECK_FALSE(s.w->linkPose(s.cabinet, "no_such_link"));
  CHECK_FALSE(s.w->articulation(s.table));
}

TEST_CASE("a door left half open stays where it is; its stops hold it at its limits") {
  CabinetScene s;
  s.w->setArticulation(s.cabinet, 0.8);
  s.w->settle(2.0);
  CHECK(s.w->articulation(s.cabinet)->position == doctest::Approx(0.8).epsilon(0.01));
  s.w->setArticulation(s.cabinet, 5.0);  // clamped to the 110 deg limit
  s.w->settle(0.5);
  CHECK(s.w->articulation(s.cabinet)->position == doctest::Approx(1.92).epsilon(0.01));
  // The handle moved with the door: 90 deg open puts it about 0.36 m out towards the robot.
  s.w->setArticulation(s.cabinet, M_PI / 2);
  CHECK(s.w->linkPose(s.cabinet, "handle")->translation().x() == doctest::Approx(0.10).epsilon(0.02));
}

TEST_CASE("the closed door blocks a held block from going in; the open door lets it in") {
  for (bool open : {false, true}) {
    CAPTURE(open);
    CabinetScene s(true);
    if (open) s.w->setArticulation(s.cabinet, 1.7);
    Eigen::Vector3d start(0.42, 0, 0.08), end(0.62, 0, 0.08);
    s.w->setJointPositions(s.panda, testing::handDownAbove(start.x(), start.y(), start.z()));
    s.w->placeInHand(s.panda, s.block);
    s.moveHand(start, end, 2.0);
    const double x = s.w->pose(s.block).translation().x();
    if (!open) {
      CHECK(x < 0.44);  // stopped by the door's face (the block's half width is 2 cm)
      CHECK(s.w->articulation(s.cabinet)->position == doctest::Approx(0).epsilon(0.02));
    } else {
      CHECK(x == doctest::Approx(0.62).epsilon(0.01));
      s.w->setGripperCommand(s.panda, 0.08);
      s.w->settle(1.0);
      CHECK_FALSE(s.w->heldObject(s.panda));
      const World::Interior inside = *s.w->interior(s.cabinet);
      Eigen::Vector3d local = inside.pose.inverse() * s.w->pose(s.block).translation();
      CHECK((local.cwiseAbs() - inside.half_extents).maxCoeff() < 0);
      CHECK(s.w->pose(s.block).translation().z() == doctest::Approx(0.04).epsilon(0.05));
    }
  }
}

TEST_CASE("closing the gripper on a handle grips it; moving the hand swings the door") {
  CabinetScene s;
  const Eigen::Vector3d handle = s.w->linkPose(s.cabinet, "handle")->translation();
  s.w->setJointPositions(s.panda, testing::handDownAbove(handle.x(), handle.y(), handle.z()));
  s.w->settle(0.2);
  s.w->setGripperCommand(s.panda, 0);
  s.w->settle(0.5);
  REQUIRE(s.w->heldHandle(s.panda) == s.cabinet);
  CHECK_FALSE(s.w->heldObject(s.panda));
  CHECK(s.w->gripperWidth(s.panda) == doctest::Approx(0.02).epsilon(0.1));
  // Pull the handle 8 cm towards the robot: the door turns about 15 deg open.
  s.moveHand(handle, handle - Eigen::Vector3d(0.08, 0.01, 0), 1.5);
  const double angle = s.w->articulation(s.cabinet)->position;
  CHECK(angle > 0.15);
  CHECK(angle < 0.35);
  s.w->setGripperCommand(s.panda, 0.08);
  s.w->settle(0.5);
  CHECK_FALSE(s.w->heldHandle(s.panda));
  s.w->settle(1.0);
  CHECK(s.w->articulation(s.cabinet)->position == doctest::Approx(angle).epsilon(0.02));
}

TEST_CASE("a drawer slides along -x and its interior moves with it") {
  SceneBuilder b;
  BodyIndex panda = b.robot("panda", {0, 0, 0});
  b.table();
  BodyIndex chest = b.urdfFixture("chest", "drawer.urdf", {0.7, 0, 0});
  auto w = testing::buildWorld(b);
  auto joint = w->articulation(chest);
  REQUIRE(joint);
  CHECK_FALSE(joint->revolute);
  CHECK(joint->axis.x() == doctest::Approx(-1));
  w->setArticulation(chest, 0.2);
  w->settle(0.5);
  CHECK(w->articulation(chest)->position == doctest::Approx(0.2).epsilon(0.01));
  CHECK(w->interior(chest)->pose.translation().x() == doctest::Approx(0.7 - 0.01 - 0.2));
  (void)panda;
}

TEST_CASE("a button toggles when the TCP comes to it, and again only after it left") {
  SceneBuilder b;
  BodyIndex panda = b.robot("panda", {0, 0, 0});
  BodyIndex lamp = b.fixtureBox("lamp", {0.1, 0.1, 0.2}, {0.5, 0, 0.1});
  b.keypoint(lamp, "button", {0, 0, 0.1});
  auto w = testing::buildWorld(b);
  REQUIRE(w->hasSwitch(lamp));
  CHECK_FALSE(w->switchedOn(lamp));
  CHECK(w->buttonPoint(lamp)->z() == doctest::Approx(0.2));
  auto go = [&](double z) {
    w->setSetpoint(panda, {testing::handDownAt(0.5, z), Eigen::VectorXd::Zero(7), {}});
    w->settle(1.0);
  };
  go(0.30);
  CHECK_FALSE(w->switchedOn(lamp));
  go(0.205);
  CHECK(w->switchedOn(lamp));
  go(0.203);  // still in the zone: no second toggle
  CHECK(w->switchedOn(lamp));
  go(0.30);
  go(0.205);
  CHECK_FALSE(w->switchedOn(lamp));
  // Snapshots keep the switch.
  WorldSnapshot before = w->snapshot();
  w->setSwitchedOn(lamp, true);
  w->restore(before);
  CHECK_FALSE(w->switchedOn(lamp));
}

TEST_CASE("a hand sweeping past a button does not press it") {
  SceneBuilder b;
  BodyIndex panda = b.robot("panda", {0, 0, 0});
  BodyIndex lamp = b.fixtureBox("lamp", {0.1, 0.1, 0.2}, {0.5, 0, 0.1});
  b.keypoint(lamp, "button", {0, 0, 0.1});
  auto w = testing::buildWorld(b);
  // Across the button 2 mm above it, 20 cm in 0.5 s (0.4 m/s through the press zone).
  const Eigen::VectorXd from = testing::handDownAt(0.40, 0.202), to = testing::handDownAt(0.60, 0.202);
  w->setSetpoint(panda, {from, Eigen::VectorXd::Zero(7), {}});
  w->settle(1.0);
  double closest = 1.0;
  const double start = w->time();
  for (int k = 1; k <= 70; ++k) {
    w->setSetpoint(panda, testing::minimumJerk(from, to, w->time() - start, 0.5));
    w->advance(0.01);
    closest = std::min(closest, (w->tcpPose(panda).translation() - *w->buttonPoint(lamp)).norm());
  }
  REQUIRE(closest < 0.015);  // it did pass through the zone
  CHECK_FALSE(w->switchedOn(lamp));
  // Coming to rest on it presses it.
  w->setSetpoint(panda, {testing::handDownAt(0.5, 0.205), Eigen::VectorXd::Zero(7), {}});
  w->settle(1.0);
  CHECK(w->switchedOn(lamp));
}

}  // namespace
}  // namespace btgc::sim

namespace btgc::sim {
namespace {

TEST_CASE("heating needs the appliance on and the object inside it") {
  SceneBuilder b;
  b.robot("panda", {0, 0, 0});
  b.table();
  BodyIndex oven = b.urdfFixture("oven", "oven.urdf", {0.62, 0, 0});
  BodyIndex pie = b.block("pie", {0.61, 0, 0.04});
  BodyIndex bread = b.block("bread", {0.3, 0.3, 0.02});
  auto w = testing::buildWorld(b);
  REQUIRE(w->hasSwitch(oven));
  CHECK(w->buttonPoint(oven)->z() == doctest::Approx(0.445));
  w->settle(2.0);
  CHECK(w->heat(pie) == doctest::Approx(0));  // off: nothing heats
  w->setSwitchedOn(oven, true);
  w->settle(2.0);
  CHECK(w->heat(pie) == doctest::Approx(2.0).epsilon(0.01));
  CHECK(w->heat(bread) == doctest::Approx(0));  // on, but the bread is outside
}

}  // namespace
}  // namespace btgc::sim
