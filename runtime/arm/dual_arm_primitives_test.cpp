// The two-arm policies of stdlib/std/dual_arm.btg on two Pandas facing each other across a table:
// a bar handed from one gripper to the other, and a 10 kg crate lifted by both arms (gripping it
// 0.45 m from their bases), which one arm alone cannot lift (its middle is 0.6 m out).
#include <doctest/doctest.h>

#include "runtime/arm/policy_world.h"

namespace btgc::arm {
namespace {

const char* kSource = R"(domain two_arms;
import "std/dual_arm.btg";

// One arm, alone, tries to pick the crate up.
// One arm grips the crate's end where it stands.
policy end_grip(r: arm, x: movable) {
  open(r);
  grip_end(r, x);
}

policy solo_lift(r: arm, x: movable) {
  open(r);
  reach(r, above(x.grasp, 10cm), 0deg);
  reach(r, x.grasp, 0deg);
  close(r);
  lift(r, 10cm);
}

scene facing {
  robot left: arm = urdf("robots/panda.urdf") at (0, 0, 0);
  robot right: arm = urdf("robots/panda.urdf") at (1.2, 0, 0) yaw 180deg;
  fixture table: place = box(1.2m, 1.0m, 4cm) at (0.6, 0, -0.02);
  fixture board: place = box(44cm, 20cm, 2cm) at (0.6, 0.3, 0.01);
  object bar: block = box(20cm, 4cm, 4cm) at (0.45, -0.25, 0.02) mass 0.2kg
    keypoint grasp = (-5cm, 0, 0);
  object crate: block = box(40cm, 6cm, 10cm) at (0.6, 0, 0.05) mass 10kg;
}
)";

struct Facing : testing::PolicyWorld {
  sim::BodyIndex left, right, table, board, bar, crate;
  Facing()
      : PolicyWorld("two_arms.btg", kSource), left(body("left")), right(body("right")),
        table(body("table")), board(body("board")), bar(body("bar")), crate(body("crate")) {
    world->settle(0.2);
  }
  double crateBottom() const { return world->pose(crate).translation().z() - 0.05; }
};

TEST_CASE("handover: the bar moves from the left hand to the right hand") {
  Facing f;
  REQUIRE(f.run("top_grasp", {f.left, f.bar}).status == StepStatus::Success);
  REQUIRE(f.run("handover", {f.left, f.right, f.bar}).status == StepStatus::Success);
  CHECK(f.world->heldObject(f.right) == f.bar);
  CHECK_FALSE(f.world->heldObject(f.left));
  // The right arm puts it down on the board, on its own.
  REQUIRE(f.run("place_on", {f.right, f.bar, f.board}).status == StepStatus::Success);
  f.world->settle(0.5);
  CHECK_FALSE(f.world->heldObject(f.right));
  CHECK(f.world->pose(f.bar).translation().z() == doctest::Approx(0.04).epsilon(0.05));
}

TEST_CASE("hand_over fails, and says why, when the giver holds nothing") {
  Facing f;
  const PolicyReport r = f.run("handover", {f.left, f.right, f.bar});
  CHECK(r.status == StepStatus::Failure);
  CHECK(r.reason.find("'left' does not hold 'bar'") != std::string::npos);
}

TEST_CASE("two arms lift the 10 kg crate and set it on the board; one arm cannot lift it") {
  {
    Facing f;
    REQUIRE(f.run("dual_lift", {f.left, f.right, f.crate}).status == StepStatus::Success);
    f.world->settle(0.5);
    CHECK(f.crateBottom() > 0.08);
    CHECK(f.world->heldObject(f.left) == f.crate);
    CHECK(f.world->heldObject(f.right) == f.crate);
    const PolicyReport placed = f.run("dual_place", {f.left, f.right, f.crate, f.board});
    REQUIRE(placed.status == StepStatus::Success);
    f.world->settle(0.5);
    CHECK_FALSE(f.world->heldObject(f.left));
    CHECK_FALSE(f.world->heldObject(f.right));
    CHECK(f.crateBottom() == doctest::Approx(0.02).epsilon(0.1));
    MESSAGE("crate placed at ", f.world->pose(f.crate).translation().transpose());
    CHECK(f.world->pose(f.crate).translation().y() == doctest::Approx(0.3).epsilon(0.05));
  }
  {
    Facing f;
    const PolicyReport r = f.run("solo_lift", {f.left, f.crate});
    CHECK(r.status == StepStatus::Failure);
    CHECK(r.reason.find("step 5 lift") == 0);
    f.world->settle(0.5);
    CHECK(f.crateBottom() < 0.03);
  }
}

TEST_CASE("each arm grips an end of the crate where it stands; both then carry it onto the board") {
  Facing f;
  REQUIRE(f.run("end_grip", {f.left, f.crate}).status == StepStatus::Success);
  f.world->settle(0.5);
  CHECK(f.world->heldObject(f.left) == f.crate);
  CHECK(f.crateBottom() < 0.01);  // gripped, not lifted
  REQUIRE(f.run("end_grip", {f.right, f.crate}).status == StepStatus::Success);
  CHECK(f.world->heldObject(f.right) == f.crate);
  CHECK(f.world->heldObject(f.left) == f.crate);
  // The carry starts from the table, below the board's top.
  REQUIRE(f.run("dual_place", {f.left, f.right, f.crate, f.board}).status == StepStatus::Success);
  f.world->settle(0.5);
  CHECK_FALSE(f.world->heldObject(f.left));
  CHECK(f.crateBottom() == doctest::Approx(0.02).epsilon(0.1));
  CHECK(f.world->pose(f.crate).translation().y() == doctest::Approx(0.3).epsilon(0.05));
}

TEST_CASE("grip_end on a fixture fails and says why") {
  Facing f;
  const PolicyReport r = f.run("end_grip", {f.left, f.table});
  CHECK(r.status == StepStatus::Failure);
  CHECK(r.reason.find("'table' is not an object") != std::string::npos);
}

}  // namespace
}  // namespace btgc::arm
