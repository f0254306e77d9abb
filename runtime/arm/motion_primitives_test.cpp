#include "runtime/arm/motion_primitives.h"

#include <doctest/doctest.h>

#include "runtime/arm/arm_run_context.h"
#include "runtime/arm/keypoints.h"
#include "runtime/sim/test_scenes.h"

namespace btgc::arm {
namespace {

using sim::testing::SceneBuilder;
constexpr double kDeg = M_PI / 180;

// Drives one step to its end (or `limit` seconds) at the control period.
StepStatus run(sim::World& world, ArmRunContext& context, PrimitiveStep& step, double limit = 20) {
  const double dt = context.options().control_period;
  StepStatus status = step.start(world, context);
  for (double t = 0; status == StepStatus::Running && t < limit; t += dt) {
    world.advance(dt);
    status = step.tick(world, dt);
  }
  return status;
}

struct Table {
  SceneBuilder builder;
  sim::BodyIndex panda = 0, a = 0;
  std::unique_ptr<sim::World> world;
  explicit Table(double block_mass = 0.1) {
    panda = builder.robot("panda", {0, 0, 0});
    builder.table();
    a = builder.block("a", {0.45, -0.1, 0.02}, block_mass);
    world = sim::testing::buildWorld(builder);
    world->setJointPositions(panda, sim::testing::readyPose());
  }
};

TEST_CASE("reach brings the TCP to a top-down pose and reports the final error") {
  Table t;
  ArmRunContext context;
  auto reach = makeReach(t.panda, {0.5, 0.1, 0.15}, 90 * kDeg);
  REQUIRE(run(*t.world, context, *reach) == StepStatus::Success);
  const Eigen::Isometry3d tcp = t.world->tcpPose(t.panda);
  CHECK((tcp.translation() - Eigen::Vector3d(0.5, 0.1, 0.15)).norm() < 5e-3);
  CHECK(tcp.linear().col(2).z() < -0.998);  // pointing down
  // The fingers open along the tool y axis; yaw 90° (or its twin 270°) puts tool x along ±y.
  CHECK(std::abs(tcp.linear().col(0).y()) > 0.998);
  const StepOutcome& o = reach->outcome();
  CHECK(o.has_target);
  CHECK(o.position_error < 5e-3);
  CHECK(o.orientation_error < 3 * kDeg);
  CHECK(o.duration > 0.3);
}

TEST_CASE("reach to an unreachable point fails at once with the IK reason") {
  Table t;
  ArmRunContext context;
  auto reach = makeReach(t.panda, {1.4, 0.0, 0.3}, 0);
  CHECK(reach->start(*t.world, context) == StepStatus::Failure);
  CHECK(reach->outcome().reason.find("beyond the arm's reach") != std::string::npos);
  CHECK(t.world->time() == 0);
}

TEST_CASE("close on nothing and open report the gripper's state") {
  Table t;
  ArmRunContext context;
  auto close = makeClose(t.panda);
  REQUIRE(run(*t.world, context, *close) == StepStatus::Success);
  CHECK(close->outcome().reason == "closed on nothing");
  CHECK(t.world->gripperWidth(t.panda) < 2e-3);
  auto open = makeOpen(t.panda);
  REQUIRE(run(*t.world, context, *open) == StepStatus::Success);
  CHECK(t.world->gripperWidth(t.panda) > t.world->gripperMaxWidth(t.panda) - 2e-3);
}

TEST_CASE("a hand-driven grasp holds the block and lift raises it") {
  Table t;
  ArmRunContext context;
  const EvaluationContext keypoints{*t.world, t.builder.domain, t.builder.scene};
  std::string error;
  const Eigen::Vector3d grasp = *keypoint(keypoints, t.a, "grasp", &error);
  REQUIRE(run(*t.world, context, *makeOpen(t.panda)) == StepStatus::Success);
  REQUIRE(run(*t.world, context, *makeReach(t.panda, above(grasp, 0.1), 0)) == StepStatus::Success);
  REQUIRE(run(*t.world, context, *makeReach(t.panda, grasp, 0)) == StepStatus::Success);
  auto close = makeClose(t.panda);
  REQUIRE(run(*t.world, context, *close) == StepStatus::Success);
  CHECK(close->outcome().reason == "holding 'a'");
  REQUIRE(t.world->heldObject(t.panda) == t.a);
  const double z0 = t.world->pose(t.a).translation().z();
  REQUIRE(run(*t.world, context, *makeLift(t.panda, 0.1)) == StepStatus::Success);
  CHECK(t.world->pose(t.a).translation().z() - z0 == doctest::Approx(0.1).epsilon(0.05));
  // retreat backs out along the approach axis: for a top-down hand, straight up.
  const Eigen::Vector3d before = t.world->tcpPose(t.panda).translation();
  REQUIRE(run(*t.world, context, *makeRetreat(t.panda, 0.05)) == StepStatus::Success);
  const Eigen::Vector3d moved = t.world->tcpPose(t.panda).translation() - before;
  CHECK(moved.z() == doctest::Approx(0.05).epsilon(0.1));
  CHECK(moved.head<2>().norm() < 3e-3);
}

TEST_CASE("lift fails when the held object is lost on the way") {
  Table t;
  ArmRunContext context;
  t.world->placeInHand(t.panda, t.a);
  auto lift = makeLift(t.panda, 0.1);
  REQUIRE(lift->start(*t.world, context) == StepStatus::Running);
  const double dt = context.options().control_period;
  StepStatus status = StepStatus::Running;
  for (int i = 0; i < 20 && status == StepStatus::Running; ++i) {
    t.world->advance(dt);
    status = lift->tick(*t.world, dt);
  }
  REQUIRE(status == StepStatus::Running);
  // Something knocks the block out of the hand (a teleport unwelds it).
  Eigen::Isometry3d away = Eigen::Isometry3d::Identity();
  away.translation() = Eigen::Vector3d(0.3, 0.3, 0.02);
  t.world->setObjectPose(t.a, away);
  t.world->advance(dt);
  CHECK(lift->tick(*t.world, dt) == StepStatus::Failure);
  CHECK(lift->outcome().reason == "lift: dropped 'a'");
}

TEST_CASE("lifting a mass beyond the torque limits fails instead of pretending") {
  Table t(15.0);
  ArmRunContext context;
  t.world->placeInHand(t.panda, t.a);
  auto lift = makeLift(t.panda, 0.1);
  CHECK(run(*t.world, context, *lift) == StepStatus::Failure);
  CHECK_FALSE(lift->outcome().reason.empty());
  MESSAGE("15 kg lift: " << lift->outcome().reason);
}

TEST_CASE("require_empty refuses a full hand at once and lets an empty one through unmoved") {
  // For a door or switch policy of one's own: opening the hand for the handle would drop what
  // it carries, and the trial would "open the door" while losing the object.
  Table t;
  ArmRunContext context;
  auto empty = makeRequireEmpty(t.panda);
  CHECK(empty->start(*t.world, context) == StepStatus::Success);
  CHECK(t.world->time() == 0);
  t.world->placeInHand(t.panda, t.a);
  auto full = makeRequireEmpty(t.panda);
  CHECK(full->start(*t.world, context) == StepStatus::Failure);
  CHECK(full->outcome().reason == "require_empty: the hand holds 'a'; the policy needs it empty");
  CHECK(t.world->heldObject(t.panda) == t.a);
}

TEST_CASE("wait lets time pass") {
  Table t;
  ArmRunContext context;
  auto wait = makeWait(0.5);
  REQUIRE(run(*t.world, context, *wait) == StepStatus::Success);
  CHECK(t.world->time() == doctest::Approx(0.5).epsilon(0.01));
}

}  // namespace
}  // namespace btgc::arm
