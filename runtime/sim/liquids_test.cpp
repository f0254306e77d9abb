// The pour rule: a vessel tilted over another's mouth fills it; tilted over nothing it spills;
// upright it keeps its liquid.
#include <doctest/doctest.h>

#include <cmath>

#include "runtime/sim/test_scenes.h"

namespace btgc::sim {
namespace {

using testing::SceneBuilder;

// A 6 x 6 x 8 cm carton lying on its side on a pedestal, its mouth (at x = 0.49) pointing +x
// over a cup of the same size standing on the table at x = `cup_x`.
struct PourScene {
  SceneBuilder b;
  BodyIndex carton = 0, cup = 0;
  std::unique_ptr<World> w;
  explicit PourScene(double cup_x, bool lying = true) {
    b.table();
    b.fixtureBox("pedestal", {0.10, 0.10, 0.12}, {0.43, 0, 0.06});
    cup = b.box("cup", model::BodyRole::Object, {0.06, 0.06, 0.08}, {cup_x, 0, 0.04}, 0.05);
    b.keypoint(cup, "mouth", {0, 0, 0.04});
    carton = b.box("carton", model::BodyRole::Object, {0.06, 0.06, 0.08},
                   {0.45, 0, lying ? 0.15 : 0.16}, 0.05);
    b.keypoint(carton, "mouth", {0, 0, 0.04});
    w = testing::buildWorld(b);
    if (lying) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
      pose.translation() = Eigen::Vector3d(0.45, 0, 0.15);
      w->setObjectPose(carton, pose);
    }
  }
};

TEST_CASE("a carton tilted 90 deg over a cup pours half of itself into it") {
  PourScene s(0.51);
  REQUIRE(s.w->isVessel(s.carton));
  const double capacity = s.w->liquidCapacity(s.carton);
  CHECK(capacity == doctest::Approx(0.06 * 0.06 * 0.08));
  CHECK(s.w->mouthPoint(s.carton)->x() == doctest::Approx(0.49));
  s.w->setLiquidVolume(s.carton, capacity);
  s.w->settle(0.5);
  // Pouring at a quarter of the capacity per second: a quarter is out after about 1 s.
  CHECK(s.w->liquidVolume(s.cup) / capacity == doctest::Approx(0.125).epsilon(0.1));
  s.w->settle(2.5);
  CHECK((s.w->pose(s.carton).translation() - Eigen::Vector3d(0.45, 0, 0.15)).norm() < 0.005);
  CHECK(s.w->liquidVolume(s.carton) / capacity == doctest::Approx(0.5).epsilon(0.01));
  CHECK(s.w->liquidVolume(s.cup) / capacity == doctest::Approx(0.5).epsilon(0.01));
  CHECK(s.w->spilledVolume() == doctest::Approx(0));
}

TEST_CASE("tilted over nothing the liquid spills; upright it stays") {
  PourScene away(0.65);
  const double capacity = away.w->liquidCapacity(away.carton);
  away.w->setLiquidVolume(away.carton, capacity);
  away.w->settle(3.0);
  CHECK(away.w->liquidVolume(away.cup) == doctest::Approx(0));
  CHECK(away.w->spilledVolume() / capacity == doctest::Approx(0.5).epsilon(0.01));

  PourScene upright(0.51, false);
  upright.w->setLiquidVolume(upright.carton, capacity);
  upright.w->settle(2.0);
  CHECK(upright.w->liquidVolume(upright.carton) == doctest::Approx(capacity));
  CHECK(upright.w->liquidVolume(upright.cup) == doctest::Approx(0));
  // A snapshot keeps the volumes.
  WorldSnapshot before = upright.w->snapshot();
  upright.w->setLiquidVolume(upright.carton, 0);
  upright.w->restore(before);
  CHECK(upright.w->liquidVolume(upright.carton) == doctest::Approx(capacity));
  CHECK_FALSE(upright.w->isVessel(upright.w->findBody("pedestal").value()));
}

}  // namespace
}  // namespace btgc::sim
