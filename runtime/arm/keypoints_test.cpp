#include "runtime/arm/keypoints.h"

#include <doctest/doctest.h>

#include "runtime/sim/test_scenes.h"

namespace btgc::arm {
namespace {

using sim::testing::SceneBuilder;

bool near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tolerance = 1e-9) {
  return (a - b).norm() <= tolerance;
}

TEST_CASE("keypoints come from the body's current pose and shape") {
  SceneBuilder b;
  b.robot("panda", {0, 0, 0});
  const sim::BodyIndex table = b.table();
  const sim::BodyIndex a = b.block("a", {0.45, -0.1, 0.02});
  const sim::BodyIndex tall =
      b.box("tall", model::BodyRole::Object, {0.02, 0.04, 0.1}, {0.45, 0.1, 0.05}, 0.1);
  // A keypoint declared in the scene, 1 cm below the top of `tall`.
  b.scene.bodies[tall].keypoints.push_back({b.domain.symbols.intern("handle"), {0, 0, 0.04}});
  auto world = sim::testing::buildWorld(b);
  const EvaluationContext context{*world, b.domain, b.scene};
  std::string error;

  CHECK(near(*keypoint(context, table, "top", &error), {0.5, 0, 0}));
  CHECK(near(*keypoint(context, a, "center", &error), {0.45, -0.1, 0.02}, 1e-6));
  CHECK(near(*keypoint(context, a, "top", &error), {0.45, -0.1, 0.04}, 1e-6));
  CHECK(near(*keypoint(context, a, "grasp", &error), {0.45, -0.1, 0.02}, 1e-6));
  CHECK(near(*keypoint(context, tall, "handle", &error), {0.45, 0.1, 0.09}, 1e-6));

  // Lying on its side (turned 90° about x), `tall` is 4 cm high: its top follows the pose.
  Eigen::Isometry3d lying = Eigen::Isometry3d::Identity();
  lying.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  lying.translation() = Eigen::Vector3d(0.3, 0.2, 0.02);
  world->setObjectPose(tall, lying);
  CHECK(near(*keypoint(context, tall, "top", &error), {0.3, 0.2, 0.04}, 1e-6));
  CHECK(near(*keypoint(context, tall, "handle", &error), {0.3, 0.16, 0.02}, 1e-6));

  CHECK_FALSE(keypoint(context, a, "spout", &error));
  CHECK(error == "'a' has no keypoint 'spout'");
}

TEST_CASE("above and place_point") {
  SceneBuilder b;
  b.robot("panda", {0, 0, 0});
  b.table();
  const sim::BodyIndex a = b.block("a", {0.45, -0.1, 0.02});
  const sim::BodyIndex c = b.block("c", {0.45, 0.1, 0.02});
  auto world = sim::testing::buildWorld(b);
  const EvaluationContext context{*world, b.domain, b.scene};
  std::string error;
  CHECK(near(above({1, 2, 3}, 0.5), {1, 2, 3.5}));
  // The hand holds a at its centre: for a to sit on c, the hand goes 2 cm above c's top.
  CHECK(near(*placePoint(context, a, c, &error), {0.45, 0.1, 0.06}, 1e-6));
}

TEST_CASE("place_point on a table is the free spot nearest its centre") {
  SceneBuilder b;
  const sim::BodyIndex panda = b.robot("panda", {0, 0, 0});
  const sim::BodyIndex table = b.table();  // 1.0 x 1.2 m, its top's centre at (0.5, 0)
  const sim::BodyIndex held = b.block("held", {0.3, 0.3, 0.02});
  const sim::BodyIndex other = b.block("other", {0.2, -0.4, 0.02});
  auto world = sim::testing::buildWorld(b);
  const EvaluationContext context{*world, b.domain, b.scene};
  std::string error;
  world->placeInHand(panda, held);
  // Nothing near the centre: the centre.
  const Eigen::Vector3d centre = *placePoint(context, held, table, &error);
  CHECK((centre.head<2>() - Eigen::Vector2d(0.5, 0)).norm() < 1e-6);
  // A block standing there: 4 cm blocks have outlines 2.83 cm round and keep 1 cm apart (6.66 cm
  // between centres), so the first ring of spots (2 cm apart) with room is the one at 8 cm.
  world->setObjectPose(other, Eigen::Isometry3d(Eigen::Translation3d(0.5, 0, 0.02)));
  const Eigen::Vector3d beside = *placePoint(context, held, table, &error);
  CHECK((beside - centre).head<2>().norm() == doctest::Approx(0.08));
  CHECK(beside.z() == doctest::Approx(centre.z()));
}

TEST_CASE("place_point keeps a fixture's button free") {
  // A lamp whose switch is in the middle of its top: the hand setting a block down there would
  // press it. The block's outline (2.83 cm) keeps out of the press zone (1.5 cm) with 2 cm more:
  // the first ring with room is the one at 8 cm.
  SceneBuilder b;
  const sim::BodyIndex panda = b.robot("panda", {0, 0, 0});
  const sim::BodyIndex lamp = b.fixtureBox("lamp", {0.3, 0.3, 0.2}, {0.5, 0, 0.1});
  b.keypoint(lamp, "button", {0, 0, 0.1});
  const sim::BodyIndex held = b.block("held", {0.3, 0.3, 0.02});
  auto world = sim::testing::buildWorld(b);
  const EvaluationContext context{*world, b.domain, b.scene};
  std::string error;
  world->placeInHand(panda, held);
  const Eigen::Vector3d spot = *placePoint(context, held, lamp, &error);
  CHECK((spot.head<2>() - Eigen::Vector2d(0.5, 0)).norm() == doctest::Approx(0.08));
  CHECK(world->keepsButtonFree(lamp, spot, 0.0283));
}

}  // namespace
}  // namespace btgc::arm
