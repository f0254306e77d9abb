// The standard senses on real worlds built from the examples: the world is arranged by hand
// (teleports and the assisted grasp), then simulated, then sensed.
#include <doctest/doctest.h>

#include "runtime/sense/sense.h"
#include "runtime/sense/test_worlds.h"

namespace btgc::sense {
namespace {

using testing::Example;

struct Sensed {
  const Example& example;
  PredicateSensor sensor;
  explicit Sensed(const Example& e) : example(e), sensor(*e.domain, *e.set) {}
  bool operator()(const sim::World& world, const std::string& literal) const {
    const model::GroundLiteral lit = example.literal(literal);
    std::optional<bool> value = sensor.holds(world, lit.predicate, lit.args);
    REQUIRE_MESSAGE(value, literal);
    return *value;
  }
};

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(x, y, z);
  return pose;
}

TEST_CASE("the initial Blocks scene reads as its task set's init") {
  Example blocks("blocks.btg");
  Sensed holds(blocks);
  std::unique_ptr<sim::World> world = blocks.world();
  world->settle(0.2);
  for (const char* block : {"a", "b", "c", "d"}) {
    const std::string x = block;
    CHECK(holds(*world, "On(" + x + ", table)"));
    CHECK(holds(*world, "Clear(" + x + ")"));
    CHECK_FALSE(holds(*world, "Holding(panda, " + x + ")"));
    CHECK(holds(*world, "InReach(panda, " + x + ")"));
  }
  CHECK(holds(*world, "HandEmpty(panda)"));
  CHECK_FALSE(holds(*world, "On(a, b)"));
  CHECK_FALSE(holds(*world, "Clear(table)"));  // blocks stand on it
}

TEST_CASE(
    "a block dropped onto another comes to rest on it, and the lower one is no longer clear") {
  Example blocks("blocks.btg");
  Sensed holds(blocks);
  std::unique_ptr<sim::World> world = blocks.world();
  const Eigen::Vector3d b = world->pose(blocks.body("b")).translation();
  world->setObjectPose(blocks.body("a"), at(b.x(), b.y(), b.z() + 0.07));  // 3 cm above b
  world->advance(0.02);
  CHECK_FALSE(holds(*world, "On(a, b)"));  // still falling
  CHECK(holds(*world, "Clear(b)"));
  world->settle(0.6);
  CHECK(holds(*world, "On(a, b)"));
  CHECK_FALSE(holds(*world, "On(a, table)"));
  CHECK_FALSE(holds(*world, "Clear(b)"));
  CHECK(holds(*world, "Clear(a)"));
  CHECK(holds(*world, "On(b, table)"));
}

TEST_CASE("a block in the hand is held, not on anything, and the hand is not empty") {
  Example blocks("blocks.btg");
  Sensed holds(blocks);
  std::unique_ptr<sim::World> world = blocks.world();
  world->placeInHand(blocks.body("panda"), blocks.body("c"));
  world->settle(0.3);
  CHECK(holds(*world, "Holding(panda, c)"));
  CHECK_FALSE(holds(*world, "HandEmpty(panda)"));
  CHECK_FALSE(holds(*world, "On(c, table)"));
  CHECK_FALSE(holds(*world, "Holding(panda, a)"));
}

TEST_CASE("a block beside a region does not occupy it; one inside does") {
  Example cover("cover.btg");
  Sensed holds(cover);
  std::unique_ptr<sim::World> world = cover.world();
  const Eigen::Vector3d p = world->pose(cover.body("place_a")).translation();
  // Region 8 cm wide, block 4 cm: 7 cm off-centre leaves 1 mm of overlap, under clear_inset.
  world->setObjectPose(cover.body("a"), at(p.x() + 0.061, p.y(), 0.0205));
  world->settle(0.3);
  CHECK(holds(*world, "Clear(place_a)"));
  CHECK_FALSE(holds(*world, "On(a, place_a)"));
  CHECK(holds(*world, "On(a, table)"));
  world->setObjectPose(cover.body("a"), at(p.x() + 0.01, p.y(), 0.0205));
  world->settle(0.3);
  CHECK_FALSE(holds(*world, "Clear(place_a)"));
  CHECK(holds(*world, "On(a, place_a)"));
  CHECK(holds(*world, "On(a, table)"));  // a region lies on the table: both hold
}

TEST_CASE("an object far from the robot is out of reach") {
  Example blocks("blocks.btg");
  Sensed holds(blocks);
  std::unique_ptr<sim::World> world = blocks.world();
  world->setObjectPose(blocks.body("d"), at(0.95, 0.55, 0.0205));
  world->settle(0.2);
  CHECK_FALSE(holds(*world, "InReach(panda, d)"));
  CHECK(holds(*world, "On(d, table)"));
}

}  // namespace
}  // namespace btgc::sense
