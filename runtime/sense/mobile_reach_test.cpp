// in_reach for a robot on a mobile base (the Fetch of examples/tidy_home.btg): it follows the
// base, and its realizer places the base where navigate would.
#include <doctest/doctest.h>

#include "runtime/arm/arm_run_context.h"
#include "runtime/arm/base_primitives.h"
#include "runtime/arm/motion_primitives.h"
#include "runtime/sense/realize.h"
#include "runtime/sense/test_worlds.h"

namespace btgc::sense {
namespace {

using testing::Example;

bool holds(const Example& e, const PredicateSensor& sensor, const sim::World& w,
           const std::string& text) {
  const model::GroundLiteral lit = e.literal(text);
  return sensor.holds(w, lit.predicate, lit.args).value_or(false);
}

TEST_CASE("in reach follows the base: the table left behind goes out of reach, the one driven to comes in") {
  Example home("tidy_home.btg");
  PredicateSensor sensor(*home.domain, *home.set);
  std::unique_ptr<sim::World> world = home.world();
  CHECK(holds(home, sensor, *world, "InReach(fetch, table)"));
  CHECK_FALSE(holds(home, sensor, *world, "InReach(fetch, breakfast_table)"));
  CHECK_FALSE(holds(home, sensor, *world, "InReach(fetch, cabinet)"));

  arm::ArmRunContext context;
  auto drive = arm::makeNavigate(home.body("fetch"), home.body("breakfast_table"));
  arm::StepStatus status = drive->start(*world, context);
  bool in_reach_while_driving = false;
  for (double t = 0; status == arm::StepStatus::Running && t < 60; t += 0.01) {
    world->advance(0.01);
    status = drive->tick(*world, 0.01);
    // Half-way there, nothing is in reach: the base is moving.
    if (status == arm::StepStatus::Running && t > 2 && t < 5)
      in_reach_while_driving = in_reach_while_driving ||
                               holds(home, sensor, *world, "InReach(fetch, table)") ||
                               holds(home, sensor, *world, "InReach(fetch, breakfast_table)");
  }
  REQUIRE_MESSAGE(status == arm::StepStatus::Success, drive->outcome().reason);
  CHECK_FALSE(in_reach_while_driving);
  CHECK(holds(home, sensor, *world, "InReach(fetch, breakfast_table)"));
  CHECK_FALSE(holds(home, sensor, *world, "InReach(fetch, table)"));
  // What lies on the breakfast table is in reach of the arm now: the hand gets to the pen.
  auto reach = arm::makeReach(home.body("fetch"),
                              world->pose(home.body("pen")).translation() + Eigen::Vector3d(0, 0, 0.1), 0);
  status = reach->start(*world, context);
  for (double t = 0; status == arm::StepStatus::Running && t < 30; t += 0.01) {
    world->advance(0.01);
    status = reach->tick(*world, 0.01);
  }
  CHECK_MESSAGE(status == arm::StepStatus::Success, reach->outcome().reason);
}

TEST_CASE("the in reach realizer puts a mobile base in front of the fixture, or turns it away") {
  Example home("tidy_home.btg");
  PredicateSensor sensor(*home.domain, *home.set);
  {
    std::unique_ptr<sim::World> world = home.world();
    const RealizeResult r = realizeState(*world, sensor, {home.literal("InReach(fetch, cabinet)")});
    std::string problems;
    for (const std::string& p : r.problems) problems += p + "; ";
    CHECK_MESSAGE(r.ok, problems);
    CHECK(holds(home, sensor, *world, "InReach(fetch, cabinet)"));
    CHECK_FALSE(holds(home, sensor, *world, "InReach(fetch, table)"));
    // The objects stayed where they were.
    CHECK(holds(home, sensor, *world, "On(book, table)"));
  }
  {
    std::unique_ptr<sim::World> world = home.world();
    const RealizeResult r =
        realizeState(*world, sensor, {home.literal("not InReach(fetch, table)")});
    CHECK(r.ok);
    CHECK_FALSE(holds(home, sensor, *world, "InReach(fetch, table)"));
    CHECK(holds(home, sensor, *world, "On(book, table)"));
  }
}

TEST_CASE("an object set up in the Fetch's hand is carried as a drive leaves it: the put starts from there") {
  // At the arm's zero configuration the book stood in the wall cabinet, and PutIn's first reach
  // was blocked; set up as carried, PutIn runs through.
  Example home("tidy_home.btg");
  PredicateSensor sensor(*home.domain, *home.set);
  std::unique_ptr<sim::World> world = home.world();
  const RealizeResult r = realizeState(
      *world, sensor,
      {home.literal("Holding(fetch, book)"), home.literal("InReach(fetch, cabinet)"),
       home.literal("IsOpen(cabinet)")});
  std::string problems;
  for (const std::string& p : r.problems) problems += p + "; ";
  REQUIRE_MESSAGE(r.ok, problems);
  const Eigen::Isometry3d base = world->basePose(home.body("fetch"));
  const Eigen::Vector3d hand = base.inverse() * world->tcpPose(home.body("fetch")).translation();
  CHECK(hand.x() == doctest::Approx(0.45).epsilon(0.05));
  CHECK(std::abs(hand.y()) < 0.02);
  const std::vector<ExecutionRecord> runs =
      testing::runActions(home, *world, sensor, {"PutIn(fetch, book, cabinet)"});
  REQUIRE(runs.size() == 1);
  CHECK_MESSAGE(runs[0].status == bt::NodeStatus::Success, runs[0].reason);
  CHECK(holds(home, sensor, *world, "In(book, cabinet)"));
}

}  // namespace
}  // namespace btgc::sense
