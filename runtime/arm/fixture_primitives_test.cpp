// The household policy templates on a cabinet and a drawer chest (stdlib/std/household.btg over
// stdlib/robots/fixtures/*.urdf): opening and closing a door, putting a block into a cabinet
// (which a closed door physically prevents), pulling a drawer, pressing a switch.
#include <doctest/doctest.h>

#include "runtime/arm/arm_run_context.h"
#include "runtime/arm/policy_world.h"

namespace btgc::arm {
namespace {

const char* kSource = R"(domain fixture_policies;
import "std/household.btg";

policy careful_open(r: arm, c: container) {
  require_empty(r);
  open(r);
  reach(r, above(c.handle, 8cm), 0deg);
  reach(r, c.handle, 0deg);
  close(r);
  swing(r, c.handle, c.hinge, 90deg);
  open(r);
  retreat(r, 8cm);
}

policy pull_drawer(r: arm, c: container) {
  open(r);
  reach(r, above(c.handle, 8cm), 0deg);
  reach(r, c.handle, 0deg);
  close(r);
  pull(r, c.handle, 20cm);
  open(r);
  retreat(r, 8cm);
}

scene kitchen {
  robot panda: arm = urdf("robots/panda.urdf") at (0, 0, 0);
  fixture table: place = box(1.0m, 1.4m, 4cm) at (0.5, 0, -0.02);
  fixture cabinet: container = urdf("robots/fixtures/cabinet.urdf") at (0.62, 0, 0);
  fixture chest: container = urdf("robots/fixtures/drawer.urdf") at (0.72, 0.45, 0) yaw 0deg;
  fixture lamp: device = box(8cm, 8cm, 20cm) at (0.4, -0.4, 0.1) keypoint button = (0, 0, 10cm);
  object a: block = box(4cm, 4cm, 4cm) at (0.35, 0.3, 0.02) mass 0.1kg;
}
)";

struct Kitchen : testing::PolicyWorld {
  sim::BodyIndex panda, cabinet, chest, lamp, a;
  Kitchen()
      : PolicyWorld("fixture_policies.btg", kSource), panda(body("panda")),
        cabinet(body("cabinet")), chest(body("chest")), lamp(body("lamp")), a(body("a")) {}
  double door() const { return world->articulation(cabinet)->position; }
  bool aInside() const {
    const sim::World::Interior inside = *world->interior(cabinet);
    const Eigen::Vector3d local = inside.pose.inverse() * world->pose(a).translation();
    return (local.cwiseAbs() - inside.half_extents).maxCoeff() < 0;
  }
};

TEST_CASE("open_door swings the cabinet door open; it stays; close_door shuts it") {
  Kitchen k;
  REQUIRE(k.run("open_door", {k.panda, k.cabinet}).status == StepStatus::Success);
  k.world->settle(1.0);
  const double opened = k.door();
  CHECK(opened > 80 * M_PI / 180);
  CHECK(opened < 100 * M_PI / 180);
  CHECK_FALSE(k.world->heldHandle(k.panda));
  REQUIRE(k.run("close_door", {k.panda, k.cabinet}).status == StepStatus::Success);
  k.world->settle(0.5);
  CHECK(k.door() < 5 * M_PI / 180);
}

TEST_CASE("a door policy that starts with require_empty refuses a full hand and keeps the block") {
  // open_door opens the fingers first and drops what they hold; careful_open (kSource) asks
  // first. (The stdlib's door and switch policies do not: with them refusing, Tidy Home from
  // holes in Simbody lost its Place at seeds 1 and 2; docs/grounding.md, session 18.)
  Kitchen k;
  k.world->placeInHand(k.panda, k.a);
  const double shut = k.door();
  const PolicyReport careful = k.run("careful_open", {k.panda, k.cabinet});
  CHECK(careful.status == StepStatus::Failure);
  CHECK(careful.reason.find("require_empty: the hand holds 'a'") != std::string::npos);
  CHECK(k.world->heldObject(k.panda) == k.a);
  CHECK(k.door() == doctest::Approx(shut).epsilon(1e-6));
  // The stdlib's open_door from the same start lets the block go.
  k.run("open_door", {k.panda, k.cabinet});
  CHECK_FALSE(k.world->heldObject(k.panda));
}

TEST_CASE("a door pushed further than its stop is shut; a shut one pushed stays shut") {
  // close_door's swing is relative: 110 deg from a door open 60 deg ends at the stop, not in a
  // hand straining past it; from a shut door it does not move.
  Kitchen k;
  k.world->setArticulation(k.cabinet, 60 * M_PI / 180);
  k.world->settle(0.5);
  const double swing = -110 * M_PI / 180, approach = 0.08;
  REQUIRE(k.run("close_door", {k.panda, k.cabinet}, {swing, approach}).status == StepStatus::Success);
  k.world->settle(0.5);
  CHECK(k.door() < 5 * M_PI / 180);
  REQUIRE(k.run("close_door", {k.panda, k.cabinet}, {swing, approach}).status == StepStatus::Success);
  k.world->settle(0.5);
  CHECK(k.door() < 5 * M_PI / 180);
}

TEST_CASE("put_inside: a closed door blocks the block; through the open door it goes in") {
  Kitchen k;
  REQUIRE(k.run("top_grasp", {k.panda, k.a}).status == StepStatus::Success);
  REQUIRE(k.world->heldObject(k.panda) == k.a);
  const PolicyReport blocked = k.run("put_inside", {k.panda, k.a, k.cabinet});
  CHECK(blocked.status == StepStatus::Failure);
  // The block meets the door on the way in: the arm stalls against it.
  CHECK(blocked.reason.find("step 2 reach") == 0);
  CHECK((blocked.reason.find("blocked") != std::string::npos ||
         blocked.reason.find("timed out") != std::string::npos));
  CHECK_FALSE(k.aInside());
  CHECK(k.door() < 0.05);

  Kitchen open;
  open.world->setArticulation(open.cabinet, M_PI / 2);
  REQUIRE(open.run("top_grasp", {open.panda, open.a}).status == StepStatus::Success);
  REQUIRE(open.run("put_inside", {open.panda, open.a, open.cabinet}).status == StepStatus::Success);
  open.world->settle(0.5);
  CHECK(open.aInside());
  CHECK_FALSE(open.world->heldObject(open.panda));
}

TEST_CASE("a drawer is pulled out by its handle; press_switch turns a lamp on") {
  Kitchen k;
  REQUIRE(k.run("pull_drawer", {k.panda, k.chest}).status == StepStatus::Success);
  k.world->settle(0.5);
  CHECK(k.world->articulation(k.chest)->position == doctest::Approx(0.2).epsilon(0.1));
  CHECK_FALSE(k.world->switchedOn(k.lamp));
  REQUIRE(k.run("press_switch", {k.panda, k.lamp}).status == StepStatus::Success);
  CHECK(k.world->switchedOn(k.lamp));
}

TEST_CASE("swing and pull need a gripped handle, of the right kind") {
  Kitchen k;
  std::string error;
  const PrimitiveRegistry& registry = standardPrimitives();
  ArmRunContext context;
  auto swing = registry.find("swing")->make_step(
      {Value::ofBody(k.panda), Value::ofPoint({0.4, 0, 0.3}), Value::ofPoint({0.46, -0.2, 0.2}),
       Value::ofNumber(1.0)},
      &error);
  REQUIRE(swing);
  CHECK(swing->start(*k.world, context) == StepStatus::Failure);
  CHECK(swing->outcome().reason ==
        "swing: the hand grips no handle (close the gripper on one first)");
}

}  // namespace
}  // namespace btgc::arm
