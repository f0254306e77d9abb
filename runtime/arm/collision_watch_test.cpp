#include "runtime/arm/collision_watch.h"

#include <doctest/doctest.h>

#include "runtime/arm/arm_run_context.h"
#include "runtime/arm/keypoints.h"
#include "runtime/arm/motion_primitives.h"
#include "runtime/sim/test_scenes.h"

namespace btgc::arm {
namespace {

using sim::testing::SceneBuilder;

StepStatus run(sim::World& world, ArmRunContext& context, PrimitiveStep& step, double limit = 20) {
  const double dt = context.options().control_period;
  StepStatus status = step.start(world, context);
  for (double t = 0; status == StepStatus::Running && t < limit; t += dt) {
    world.advance(dt);
    status = step.tick(world, dt);
  }
  return status;
}

// The deepest overlap of the robot with `body` now (0 when apart).
double deepestInto(const sim::World& world, sim::BodyIndex robot, sim::BodyIndex body) {
  double deepest = 0;
  for (const Collision& c : CollisionWatch(world, robot, std::nullopt).overlaps(world))
    if (c.body == body) deepest = std::max(deepest, c.depth);
  return deepest;
}

struct Tabletop {
  SceneBuilder builder;
  sim::BodyIndex panda = 0;
  std::unique_ptr<sim::World> world;
  Tabletop() {
    panda = builder.robot("panda", {0, 0, 0});
    builder.table();
  }
  void build() {
    world = sim::testing::buildWorld(builder);
    world->setJointPositions(panda, sim::testing::readyPose());
  }
  EvaluationContext keypoints() const { return {*world, builder.domain, builder.scene}; }
};

TEST_CASE("a reach whose path goes through a block stops at the block with a collision") {
  Tabletop t;
  // A 12 cm tall block standing across the line the hand is sent along: the fingers meet it, the
  // hand's body passes over it.
  const sim::BodyIndex c =
      t.builder.box("c", model::BodyRole::Object, {0.04, 0.04, 0.12}, {0.5, 0, 0.06}, 0.1);
  t.build();
  ArmRunContext context;
  REQUIRE(run(*t.world, context, *makeReach(t.panda, {0.5, -0.2, 0.10}, 0)) ==
          StepStatus::Success);
  const Eigen::Isometry3d c_before = t.world->pose(c);
  auto reach = makeReach(t.panda, {0.5, 0.2, 0.10}, 0);
  REQUIRE(run(*t.world, context, *reach) == StepStatus::Failure);
  const std::string& reason = reach->outcome().reason;
  CHECK(reason.rfind("reach: collision: the hand hit 'c' (", 0) == 0);
  MESSAGE(reason);
  // The arm stopped there: after a settle the hand is still short of the target, the block has
  // not moved and the hand is in it by no more than the tolerance and the stopping distance.
  t.world->settle(0.5);
  CHECK(t.world->tcpPose(t.panda).translation().y() < -0.02);
  CHECK((t.world->pose(c).translation() - c_before.translation()).norm() < 1e-3);
  const double depth = deepestInto(*t.world, t.panda, c);
  MESSAGE("the hand is " << depth * 1e3 << " mm into c after stopping");
  CHECK(depth < 0.012);
}

TEST_CASE("a pick and place does not trip the watch, and it watches throughout") {
  Tabletop t;
  const sim::BodyIndex a = t.builder.block("a", {0.45, -0.1, 0.02});
  const sim::BodyIndex b = t.builder.block("b", {0.45, 0.05, 0.02});
  t.build();
  ArmRunContext context;
  std::string error;
  const Eigen::Vector3d grasp = *keypoint(t.keypoints(), a, "grasp", &error);
  REQUIRE(run(*t.world, context, *makeOpen(t.panda)) == StepStatus::Success);
  REQUIRE(run(*t.world, context, *makeReach(t.panda, above(grasp, 0.1), 0)) == StepStatus::Success);
  // At the grasp pose the open fingers straddle the block without touching it.
  auto down = makeReach(t.panda, grasp, 0);
  REQUIRE(run(*t.world, context, *down) == StepStatus::Success);
  CHECK(deepestInto(*t.world, t.panda, a) == 0);
  REQUIRE(run(*t.world, context, *makeClose(t.panda)) == StepStatus::Success);
  REQUIRE(t.world->heldObject(t.panda) == a);
  REQUIRE(run(*t.world, context, *makeLift(t.panda, 0.1)) == StepStatus::Success);
  const Eigen::Vector3d place = *placePoint(t.keypoints(), a, b, &error);
  REQUIRE(run(*t.world, context, *makeReach(t.panda, above(place, 0.1), 0)) == StepStatus::Success);
  auto lower = makeReach(t.panda, above(place, 0.005), 0);
  REQUIRE(run(*t.world, context, *lower) == StepStatus::Success);
  REQUIRE(run(*t.world, context, *makeOpen(t.panda)) == StepStatus::Success);
  auto retreat = makeRetreat(t.panda, 0.1);
  REQUIRE(run(*t.world, context, *retreat) == StepStatus::Success);
  t.world->settle(0.3);
  const Eigen::Vector3d pa = t.world->pose(a).translation(), pb = t.world->pose(b).translation();
  CHECK((pa.head<2>() - pb.head<2>()).norm() < 5e-3);
  CHECK(pa.z() == doctest::Approx(pb.z() + 0.04).epsilon(0.02));
}

TEST_CASE("placing on a block with a taller one beside it fails when the hand meets that one") {
  Tabletop t;
  const sim::BodyIndex a = t.builder.block("a", {0.3, -0.25, 0.02});
  const sim::BodyIndex b = t.builder.block("b", {0.45, 0.05, 0.02});
  // c stands 5 cm from b, 16 cm tall: the held block clears it, the palm (20 cm wide across the
  // fingers) does not.
  const sim::BodyIndex c =
      t.builder.box("c", model::BodyRole::Fixture, {0.04, 0.04, 0.16}, {0.45, 0.12, 0.08});
  t.build();
  t.world->placeInHand(t.panda, a);
  ArmRunContext context;
  std::string error;
  const Eigen::Vector3d place = *placePoint(t.keypoints(), a, b, &error);
  REQUIRE(run(*t.world, context, *makeReach(t.panda, above(place, 0.1), 0)) == StepStatus::Success);
  auto lower = makeReach(t.panda, above(place, 0.005), 0);
  REQUIRE(run(*t.world, context, *lower) == StepStatus::Failure);
  CHECK(lower->outcome().reason.rfind("reach: collision: the hand hit 'c' (", 0) == 0);
  MESSAGE(lower->outcome().reason);
  CHECK(t.world->heldObject(t.panda) == a);  // stopped above b, still holding a
  CHECK(t.world->pose(a).translation().z() > 0.06);

  // Turned 90° (the palm along x), the same placement fits.
  t.world->setJointPositions(t.panda, sim::testing::readyPose());
  REQUIRE(run(*t.world, context, *makeReach(t.panda, above(place, 0.1), M_PI / 2)) ==
          StepStatus::Success);
  auto turned = makeReach(t.panda, above(place, 0.005), M_PI / 2);
  CHECK(run(*t.world, context, *turned) == StepStatus::Success);
  CHECK(deepestInto(*t.world, t.panda, c) == 0);
}

TEST_CASE("the arm's links are watched too") {
  Tabletop t;
  // A wall across the line, too high for the hand to pass under it with the wrist.
  const sim::BodyIndex wall =
      t.builder.box("wall", model::BodyRole::Fixture, {0.3, 0.02, 0.5}, {0.45, 0, 0.57});
  t.build();
  ArmRunContext context;
  t.world->setJointPositions(t.panda, sim::testing::handDownAbove(0.45, -0.2, 0.2));
  REQUIRE(CollisionWatch(*t.world, t.panda, std::nullopt).overlaps(*t.world).empty());
  auto reach = makeReach(t.panda, {0.45, 0.2, 0.2}, 0);
  REQUIRE(run(*t.world, context, *reach) == StepStatus::Failure);
  MESSAGE(reach->outcome().reason);
  CHECK(reach->outcome().reason.find("collision: the arm (link '") != std::string::npos);
  CHECK(reach->outcome().reason.find("hit 'wall'") != std::string::npos);
  CHECK(deepestInto(*t.world, t.panda, wall) < 0.015);
}

}  // namespace
}  // namespace btgc::arm
