// The household senses (std/household.btg) read from the physical state of a kitchen with a
// cabinet, a drawer chest and a lamp, and their realizers.
#include <doctest/doctest.h>

#include "runtime/sense/realize.h"
#include "runtime/sense/sense.h"
#include "runtime/sense/test_worlds.h"

namespace btgc::sense {
namespace {

using testing::Example;

const char* kKitchen = R"(domain kitchen;
import "std/household.btg";

scene kitchen {
  robot panda: arm = urdf("robots/panda.urdf") at (0, 0, 0);
  fixture table: place = box(1.0m, 1.4m, 4cm) at (0.5, 0, -0.02);
  fixture cabinet: container = urdf("robots/fixtures/cabinet.urdf") at (0.62, 0, 0);
  fixture chest: container = urdf("robots/fixtures/drawer.urdf") at (0.72, 0.45, 0);
  fixture lamp: device = box(8cm, 8cm, 20cm) at (0.4, -0.4, 0.1) keypoint button = (0, 0, 10cm);
  object a: block = box(4cm, 4cm, 4cm) at (0.35, 0.3, 0.02) mass 0.1kg;
  object b: block = box(4cm, 4cm, 4cm) at (0.35, -0.2, 0.02) mass 0.1kg;
}

tasks Kitchen in kitchen {
  init: HandEmpty(panda), On(a, table), On(b, table), IsClosed(cabinet), IsClosed(chest),
        IsSwitchedOff(lamp);
  task t: goal In(a, cabinet);
}
)";

struct Kitchen {
  Example example{"kitchen.btg", kKitchen};
  PredicateSensor sensor{*example.domain, *example.set};
  std::unique_ptr<sim::World> world = example.world();
  bool operator()(const std::string& literal) const {
    const model::GroundLiteral lit = example.literal(literal);
    std::optional<bool> value = sensor.holds(*world, lit.predicate, lit.args);
    REQUIRE_MESSAGE(value, literal);
    return *value;
  }
};

TEST_CASE("doors and drawers read open past half their range, closed within 5 % of shut") {
  Kitchen k;
  const sim::BodyIndex cabinet = k.example.body("cabinet"), chest = k.example.body("chest");
  CHECK(k("IsClosed(cabinet)"));
  CHECK_FALSE(k("IsOpen(cabinet)"));
  k.world->setArticulation(cabinet, 0.3);  // 17 deg: ajar, neither
  CHECK_FALSE(k("IsClosed(cabinet)"));
  CHECK_FALSE(k("IsOpen(cabinet)"));
  k.world->setArticulation(cabinet, 1.0);  // 57 deg of 110: open
  CHECK(k("IsOpen(cabinet)"));
  k.world->setArticulation(chest, 0.2);  // 20 cm of 25
  CHECK(k("IsOpen(chest)"));
  CHECK_FALSE(k("IsClosed(chest)"));
  // Fixtures without a moving part are neither.
  CHECK_FALSE(k("IsOpen(table)"));
  CHECK_FALSE(k("IsClosed(table)"));
}

TEST_CASE("switched_on follows the press rule; only fixtures with a button have a switch") {
  Kitchen k;
  CHECK(k("IsSwitchedOff(lamp)"));
  CHECK_FALSE(k("IsSwitchedOn(lamp)"));
  k.world->setSwitchedOn(k.example.body("lamp"), true);
  CHECK(k("IsSwitchedOn(lamp)"));
  CHECK_FALSE(k("IsSwitchedOff(lamp)"));
  CHECK_FALSE(k("IsSwitchedOn(table)"));
  CHECK_FALSE(k("IsSwitchedOff(table)"));
}

TEST_CASE("a fixture without a switch is set up neither on nor off, and not either") {
  Kitchen k;
  RealizeResult r = realizeState(
      *k.world, k.sensor,
      {k.example.literal("not IsSwitchedOn(table)"), k.example.literal("not IsSwitchedOff(table)")},
      {});
  for (const std::string& p : r.problems) MESSAGE(p);
  CHECK(r.ok);  // both hold as it stands: nothing to do
  r = realizeState(*k.world, k.sensor, {k.example.literal("IsSwitchedOff(table)")}, {});
  CHECK_FALSE(r.ok);
  REQUIRE_FALSE(r.problems.empty());
  CHECK(r.problems.front().find("table has no switch") != std::string::npos);
}

TEST_CASE("inside: the centre in the interior box, not held; a drawer carries what it holds") {
  Kitchen k;
  const sim::BodyIndex a = k.example.body("a"), chest = k.example.body("chest");
  CHECK_FALSE(k("In(a, cabinet)"));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0.6, 0.05, 0.04);
  k.world->setObjectPose(a, pose);
  k.world->settle(0.5);
  CHECK(k("In(a, cabinet)"));
  CHECK_FALSE(k("In(a, chest)"));
  // Into the open drawer (its floor 4 cm above the table), then the drawer is pushed shut.
  k.world->setArticulation(chest, 0.2);
  const Eigen::Vector3d floor = k.world->interior(chest)->pose.translation();
  pose.translation() = Eigen::Vector3d(floor.x(), floor.y(), floor.z() - 0.04 + 0.021);
  k.world->setObjectPose(a, pose);
  k.world->settle(0.5);
  CHECK(k("In(a, chest)"));
  CHECK_FALSE(k("In(a, cabinet)"));
}

TEST_CASE("realizers open, close, switch and put inside; the result is sensed again") {
  Kitchen k;
  RealizeResult r = realizeState(
      *k.world, k.sensor,
      {k.example.literal("IsOpen(cabinet)"), k.example.literal("In(b, cabinet)"),
       k.example.literal("IsSwitchedOn(lamp)"), k.example.literal("not IsClosed(chest)"),
       k.example.literal("not IsOpen(chest)")},
      {});
  for (const std::string& p : r.problems) MESSAGE(p);
  CHECK(r.ok);
  CHECK(k("IsOpen(cabinet)"));
  CHECK(k("In(b, cabinet)"));
  CHECK(k("IsSwitchedOn(lamp)"));
  CHECK_FALSE(k("IsClosed(chest)"));
  CHECK_FALSE(k("IsOpen(chest)"));
  // And back: b out of the cabinet, the door shut, the lamp off.
  r = realizeState(*k.world, k.sensor,
                   {k.example.literal("not In(b, cabinet)"), k.example.literal("IsClosed(cabinet)"),
                    k.example.literal("IsSwitchedOff(lamp)")},
                   {});
  for (const std::string& p : r.problems) MESSAGE(p);
  CHECK(r.ok);
  CHECK_FALSE(k("In(b, cabinet)"));
  CHECK(k("IsClosed(cabinet)"));
  CHECK(k("IsSwitchedOff(lamp)"));
}

TEST_CASE("a wide door is set up open by a quarter turn, from which the close policy shuts it") {
  // The wall cabinet's door turns 170°: at 80 % of that (136°) no close_door swing (at most
  // 110°) shut it, and Close never learned IsClosed(c).
  Example home("tidy_home.btg");
  PredicateSensor sensor(*home.domain, *home.set);
  std::unique_ptr<sim::World> world = home.world();
  const RealizeResult r = realizeState(
      *world, sensor, {home.literal("IsOpen(cabinet)"), home.literal("InReach(fetch, cabinet)")});
  for (const std::string& p : r.problems) MESSAGE(p);
  REQUIRE(r.ok);
  const auto door = world->articulation(home.body("cabinet"));
  REQUIRE(door);
  CHECK(door->position == doctest::Approx(M_PI / 2).epsilon(0.02));
  const std::vector<ExecutionRecord> runs =
      testing::runActions(home, *world, sensor, {"Close(fetch, cabinet)"});
  REQUIRE(runs.size() == 1);
  CHECK_MESSAGE(runs[0].status == bt::NodeStatus::Success, runs[0].reason);
  const model::GroundLiteral closed = home.literal("IsClosed(cabinet)");
  CHECK(sensor.holds(*world, closed.predicate, closed.args).value_or(false));
}

}  // namespace
}  // namespace btgc::sense
