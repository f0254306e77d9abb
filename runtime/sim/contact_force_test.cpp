// Contact behaviour seen through the World: poses come from the simulation, never assumed.
#include "runtime/sim/contact_force.h"

#include <doctest/doctest.h>

#include "runtime/sim/test_scenes.h"

namespace btgc::sim {
namespace {

using testing::SceneBuilder;

Eigen::Vector3d at(const World& w, BodyIndex body) { return w.pose(body).translation(); }

bool touches(const World& w, BodyIndex body, BodyIndex other) {
  for (const Contact& c : w.contacts(body))
    if (c.other == other && c.normal_force > 0) return true;
  return false;
}

TEST_CASE("a box released above another lands on it and rests there") {
  SceneBuilder b;
  BodyIndex table = b.table();
  BodyIndex lower = b.block("lower", {0.5, 0, 0.02});
  BodyIndex upper = b.block("upper", {0.505, 0.004, 0.11});  // 5 cm above, a little off-centre
  auto w = testing::buildWorld(b);
  w->advance(1.5);
  CHECK(at(*w, upper).z() == doctest::Approx(0.06).epsilon(0.005));
  CHECK(at(*w, upper).x() == doctest::Approx(0.505).epsilon(0.01));
  CHECK(w->velocity(upper).linear.norm() < 1e-3);
  CHECK(touches(*w, upper, lower));
  CHECK_FALSE(touches(*w, upper, table));
  CHECK(touches(*w, lower, table));
  // The support's normal points up into the upper box.
  for (const Contact& c : w->contacts(upper))
    if (c.other == lower) CHECK(c.normal.z() > 0.99);
}

TEST_CASE("a box released over nothing falls to the floor") {
  SceneBuilder b;
  b.table();
  BodyIndex block = b.block("block", {1.3, 0, 0.2});  // beyond the table's edge (x <= 1.0)
  auto w = testing::buildWorld(b);
  CHECK(w->floorHeight() == doctest::Approx(-0.04));
  w->advance(1.5);
  CHECK(at(*w, block).z() == doctest::Approx(-0.04 + 0.02).epsilon(0.01));
  bool on_floor = false;
  for (const Contact& c : w->contacts(block)) on_floor = on_floor || c.other == kFloor;
  CHECK(on_floor);
}

TEST_CASE("a stack of three boxes stays put for 5 s") {
  SceneBuilder b;
  b.table();
  BodyIndex bottom = b.block("bottom", {0.5, 0, 0.02});
  BodyIndex middle = b.block("middle", {0.5, 0, 0.06});
  BodyIndex top = b.block("top", {0.5, 0, 0.10});
  auto w = testing::buildWorld(b);
  w->advance(0.2);  // settle into the contact springs
  Eigen::Vector3d start = at(*w, top);
  w->advance(5.0);
  Eigen::Vector3d drift = at(*w, top) - start;
  CHECK(drift.norm() < 1e-3);
  CHECK(std::abs(at(*w, top).x() - 0.5) < 1e-3);
  CHECK(at(*w, middle).z() == doctest::Approx(0.06).epsilon(0.005));
  CHECK(touches(*w, top, middle));
  CHECK(touches(*w, middle, bottom));
}

TEST_CASE("cylinders and spheres rest on the table") {
  SceneBuilder b;
  b.table();
  model::SceneBody cylinder;
  cylinder.name = b.domain.symbols.intern("can");
  cylinder.role = model::BodyRole::Object;
  cylinder.shape.kind = model::Shape::Kind::Cylinder;
  cylinder.shape.size = {0.03, 0.1, 0};
  cylinder.pose.position = {0.4, 0, 0.06};
  cylinder.mass = 0.2;
  b.scene.bodies.push_back(cylinder);
  model::SceneBody ball = cylinder;
  ball.name = b.domain.symbols.intern("ball");
  ball.shape.kind = model::Shape::Kind::Sphere;
  ball.shape.size = {0.03, 0, 0};
  ball.pose.position = {0.6, 0, 0.04};
  b.scene.bodies.push_back(ball);
  auto w = testing::buildWorld(b);
  w->advance(1.0);
  CHECK(w->pose(1).translation().z() == doctest::Approx(0.05).epsilon(0.01));
  CHECK(w->pose(2).translation().z() == doctest::Approx(0.03).epsilon(0.02));
  CHECK(w->velocity(1).linear.norm() < 1e-3);
}

}  // namespace
}  // namespace btgc::sim
