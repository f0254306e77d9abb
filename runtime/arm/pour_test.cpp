// pour_into (stdlib/std/household.btg): a Panda picks a full carton and tilts it over a cup;
// the liquid moves by the World's pour rule.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <utility>

#include "runtime/arm/policy_world.h"

namespace btgc::arm {
namespace {

const char* kSource = R"(domain pouring;
import "std/household.btg";

scene counter {
  robot panda: arm = urdf("robots/panda.urdf") at (0, 0, 0);
  fixture table: place = box(1.0m, 1.2m, 4cm) at (0.5, 0, -0.02);
  object milk: vessel = cylinder(3.5cm, 12cm) at (0.45, -0.15, 0.06) mass 0.3kg
    keypoint mouth = (0, 0, 6cm);
  object cup: vessel = cylinder(3.5cm, 12cm) at (0.5, 0.15, 0.06) mass 0.1kg
    keypoint mouth = (0, 0, 6cm);
}
)";

TEST_CASE("pour_into: a full carton tilted over the cup leaves both half full") {
  testing::PolicyWorld f("pouring.btg", kSource);
  const sim::BodyIndex panda = f.body("panda"), milk = f.body("milk"), cup = f.body("cup");
  sim::World& world = *f.world;
  const double capacity = world.liquidCapacity(milk);
  world.setLiquidVolume(milk, capacity);
  REQUIRE(f.run("top_grasp", {panda, milk}).status == StepStatus::Success);
  CHECK(world.liquidVolume(milk) == doctest::Approx(capacity));  // carried upright: no spill
  REQUIRE(f.run("pour_into", {panda, milk, cup}).status == StepStatus::Success);
  world.settle(0.5);
  CHECK(world.liquidVolume(milk) / capacity == doctest::Approx(0.5).epsilon(0.05));
  CHECK(world.liquidVolume(cup) / capacity == doctest::Approx(0.5).epsilon(0.05));
  CHECK(world.spilledVolume() / capacity < 0.02);
}

// A cup far out and to the side: tipping the carton away from the base would carry the hand
// out of the arm's workspace (it did, 22 mm along the arc), so tilt tips it another way.
TEST_CASE("pour_into reaches a far cup, tipping the carton whichever way the arm can") {
  for (const auto& [cup_at, angle] : {std::pair<std::string, double>{"0.7, -0.25", 1.5708},
                                      std::pair<std::string, double>{"0.55, 0.1", 1.87}}) {
    CAPTURE(cup_at);
    testing::PolicyWorld f("pouring.btg", std::string(R"(domain pouring;
import "std/household.btg";
scene counter {
  robot panda: arm = urdf("robots/panda.urdf") at (0, 0, 0);
  fixture table: place = box(1.6m, 1.6m, 4cm) at (0.5, 0, -0.02);
  object milk: vessel = cylinder(3.5cm, 12cm) at (0.3, 0, 0.06) mass 0.3kg
    keypoint mouth = (0, 0, 6cm);
  object cup: vessel = cylinder(3.5cm, 12cm) at ()") + cup_at + R"(, 0.06) mass 0.1kg
    keypoint mouth = (0, 0, 6cm);
}
)");
    const sim::BodyIndex panda = f.body("panda"), milk = f.body("milk"), cup = f.body("cup");
    sim::World& world = *f.world;
    const double capacity = world.liquidCapacity(milk);
    world.setLiquidVolume(milk, capacity);
    REQUIRE(f.run("top_grasp", {panda, milk}).status == StepStatus::Success);
    REQUIRE(f.run("pour_into", {panda, milk, cup}, {0.1, angle, 3.0}).status == StepStatus::Success);
    world.settle(0.5);
    // A vessel tilted by θ keeps 1 − θ/180° of its capacity; the rest is in the cup.
    CHECK(world.liquidVolume(cup) / capacity == doctest::Approx(angle / M_PI).epsilon(0.05));
    CHECK(world.spilledVolume() / capacity < 0.02);
  }
}

}  // namespace
}  // namespace btgc::arm
