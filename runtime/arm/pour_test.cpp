// pour_into (stdlib/std/household.btg): a Panda picks a full carton and tilts it over a cup;
// the liquid moves by the World's pour rule.
#include <doctest/doctest.h>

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

}  // namespace
}  // namespace btgc::arm
