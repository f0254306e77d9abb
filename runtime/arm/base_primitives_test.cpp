#include "runtime/arm/base_primitives.h"

#include <doctest/doctest.h>

#include <random>

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include "runtime/arm/arm_run_context.h"
#include "runtime/arm/kinematic_chain.h"
#include "runtime/arm/motion_primitives.h"
#include "runtime/sim/test_scenes.h"

namespace btgc::arm {
namespace {

using sim::testing::SceneBuilder;
using Vec2 = Eigen::Vector2d;

// Drives one step to its end (or `limit` seconds); calls `watch` after every control period.
template <typename Watch>
StepStatus run(sim::World& world, ArmRunContext& context, PrimitiveStep& step, double limit,
               Watch watch) {
  const double dt = context.options().control_period;
  StepStatus status = step.start(world, context);
  for (double t = 0; status == StepStatus::Running && t < limit; t += dt) {
    world.advance(dt);
    watch();
    status = step.tick(world, dt);
  }
  return status;
}
StepStatus run(sim::World& world, ArmRunContext& context, PrimitiveStep& step, double limit = 30) {
  return run(world, context, step, limit, [] {});
}

double clearanceOf(const Vec2& p, const std::vector<Footprint>& obstacles) {
  double d = std::numeric_limits<double>::infinity();
  for (const Footprint& f : obstacles) {
    const Eigen::Rotation2Dd back(-f.yaw);
    const Vec2 local = back * (p - f.centre);
    d = std::min(d, (local.cwiseAbs() - f.half).cwiseMax(0.0).norm());
  }
  return d;
}

TEST_CASE("the Fetch arm chain from its URDF matches the published joint table") {
  std::string error;
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(sim::testing::fetchUrdfPath());
  REQUIRE(model);
  auto chain = KinematicChain::fromUrdf(*model, "base_link", "tcp", &error);
  REQUIRE_MESSAGE(chain, error);
  REQUIRE(chain->dof() == 8);
  CHECK(chain->joints()[0].kind == ChainJoint::Kind::Prismatic);
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    JointVector q(8);
    for (int i = 0; i < 8; ++i) {
      const ChainJoint& j = chain->joints()[i];
      q[i] = std::uniform_real_distribution<double>(std::isfinite(j.lower) ? j.lower : -M_PI,
                                                    std::isfinite(j.upper) ? j.upper : M_PI)(rng);
    }
    CHECK((chain->tipPose(q).matrix() - sim::testing::fetchTableTcp(q).matrix())
              .cwiseAbs()
              .maxCoeff() < 1e-12);
  }
}

TEST_CASE("a base path goes around a wall, clear of it by the robot's radius") {
  const std::vector<Footprint> wall{Footprint{0, Vec2(1, 0), Vec2(0.1, 0.5), 0}};
  BasePath path = planBasePath(Vec2(0, 0), Vec2(2, 0), wall, 0.3);
  REQUIRE_MESSAGE(path.ok, path.reason);
  CHECK(path.points.size() == 4);  // start, two corners on one side, goal
  CHECK(path.length > 2.0);
  for (std::size_t i = 0; i + 1 < path.points.size(); ++i)
    for (double s = 0; s <= 1; s += 0.01)
      CHECK(clearanceOf(path.points[i] + s * (path.points[i + 1] - path.points[i]), wall) >=
            0.3 - 1e-9);
  // Nothing in the way: one straight leg.
  BasePath straight = planBasePath(Vec2(0, 0), Vec2(2, 0), {}, 0.3);
  REQUIRE(straight.ok);
  CHECK(straight.points.size() == 2);
  CHECK(straight.length == doctest::Approx(2.0));
}

TEST_CASE("a base path fails for a goal inside an obstacle or one walled in") {
  const std::vector<Footprint> table{Footprint{0, Vec2(2, 0), Vec2(0.3, 0.3), 0.4}};
  BasePath into = planBasePath(Vec2(0, 0), Vec2(2.2, 0.1), table, 0.3);
  CHECK_FALSE(into.ok);
  CHECK(into.reason.find("inside an obstacle") != std::string::npos);
  // Four walls around the goal, with gaps narrower than the robot.
  const std::vector<Footprint> box{Footprint{0, Vec2(3, 1), Vec2(1.1, 0.1), 0},
                                   Footprint{0, Vec2(3, -1), Vec2(1.1, 0.1), 0},
                                   Footprint{0, Vec2(2, 0), Vec2(0.1, 0.8), 0},
                                   Footprint{0, Vec2(4, 0), Vec2(0.1, 0.8), 0}};
  BasePath walled = planBasePath(Vec2(0, 0), Vec2(3, 0), box, 0.3);
  CHECK_FALSE(walled.ok);
  CHECK(walled.reason.find("no path") != std::string::npos);
}

struct Room {
  SceneBuilder builder;
  sim::BodyIndex fetch = 0, table = 0, wall = 0, cup = 0;
  std::unique_ptr<sim::World> world;
  Room() {
    fetch = builder.fetch("fetch", {0, 0, 0});
    wall = builder.fixtureBox("wall", {0.2, 1.2, 1.0}, {1.2, 0, 0.5});
    table = builder.fixtureBox("table", {0.5, 0.5, 0.04}, {2.6, 0, 0.70});
    cup = builder.block("cup", {2.5, 0.05, 0.745}, 0.1, 0.05);
    world = sim::testing::buildWorld(builder);
  }
};

TEST_CASE("navigate drives around a wall to the table, faces it, and the arm reaches from there") {
  Room room;
  ArmRunContext context;
  const std::vector<Footprint> obstacles = fixtureFootprints(*room.world);
  REQUIRE(obstacles.size() == 2);
  double closest = std::numeric_limits<double>::infinity();
  const Eigen::VectorXd q_before = room.world->q(room.fetch);
  double worst_arm_motion = 0;
  auto navigate = makeNavigate(room.fetch, room.table);
  StepStatus status = run(*room.world, context, *navigate, 60, [&] {
    const Eigen::Vector3d p = room.world->basePose(room.fetch).translation();
    closest = std::min(closest, clearanceOf(p.head<2>(), obstacles));
    // The arm joints, not the torso (joint 0): that rises to work at the table.
    worst_arm_motion = std::max(
        worst_arm_motion, (room.world->q(room.fetch) - q_before).tail(7).cwiseAbs().maxCoeff());
  });
  REQUIRE_MESSAGE(status == StepStatus::Success, navigate->outcome().reason);
  // The path kept the footprint (0.30 m) clear of the wall, give or take the tracking error.
  CHECK(closest > 0.29);
  CHECK(worst_arm_motion < 0.05);  // the arm held still
  // The torso at the height for a 0.72 m table top: 0.72 + 0.405 - 0.786 m.
  CHECK(room.world->q(room.fetch)[0] == doctest::Approx(0.339).epsilon(0.01));
  // The stand-off pose: 0.35 m from the table's edge, facing its centre.
  const sim::PlanarPose at = room.world->basePlanarPose(room.fetch);
  const Vec2 to_table = Vec2(2.6, 0) - Vec2(at.x, at.y);
  CHECK(to_table.norm() == doctest::Approx(0.25 + 0.35).epsilon(0.02));
  CHECK(std::abs(std::remainder(std::atan2(to_table.y(), to_table.x()) - at.yaw, 2 * M_PI)) <
        0.03);
  MESSAGE("navigate: " << navigate->outcome().duration << " s, " << navigate->outcome().reason);
  // Arm motions plan from where the base is now.
  auto reach = makeReach(room.fetch, Eigen::Vector3d(2.5, 0.05, 0.85), 0);
  const StepStatus reached = run(*room.world, context, *reach, 60);
  MESSAGE("reach: " << reach->outcome().duration << " s, " << reach->outcome().position_error
                    << " m, q " << room.world->q(room.fetch).transpose() << " setpoint "
                    << room.world->setpoint(room.fetch).q.transpose());
  REQUIRE_MESSAGE(reached == StepStatus::Success, reach->outcome().reason);
  CHECK((room.world->tcpPose(room.fetch).translation() - Eigen::Vector3d(2.5, 0.05, 0.85)).norm() <
        5e-3);
}

TEST_CASE("move_base into a fixture fails with the reason and the base does not move") {
  Room room;
  ArmRunContext context;
  auto move = makeMoveBase(room.fetch, Eigen::Vector3d(2.6, 0.1, 0), 0);
  CHECK(run(*room.world, context, *move) == StepStatus::Failure);
  CHECK(move->outcome().reason.find("inside an obstacle") != std::string::npos);
  CHECK(std::abs(room.world->basePlanarPose(room.fetch).x) < 1e-3);
  // A robot without a mobile base cannot drive.
  SceneBuilder b;
  sim::BodyIndex panda = b.robot("panda", {0, 0, 0});
  auto world = sim::testing::buildWorld(b);
  auto drive = makeMoveBase(panda, Eigen::Vector3d(1, 0, 0), 0);
  CHECK(run(*world, context, *drive) == StepStatus::Failure);
  CHECK(drive->outcome().reason.find("no mobile base") != std::string::npos);
}

}  // namespace
}  // namespace btgc::arm
