#include "runtime/sim/world.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "runtime/sim/test_scenes.h"

namespace btgc::sim {
namespace {

using testing::SceneBuilder;

TEST_CASE("the simulated Panda's TCP matches forward kinematics from the MDH table") {
  SceneBuilder b;
  BodyIndex panda = b.robot("panda", {0.1, -0.2, 0.05}, 0.3);
  auto world = testing::buildWorld(b);
  REQUIRE(world->jointNames(panda).size() == 7);
  const auto& limits = world->jointLimits(panda);
  Eigen::Isometry3d base = Eigen::Translation3d(0.1, -0.2, 0.05) *
                           Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ());
  std::mt19937 rng(42);
  double worst = 0;
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i)
      q[i] = std::uniform_real_distribution<double>(limits[i].lower, limits[i].upper)(rng);
    world->setJointPositions(panda, q);
    Eigen::Isometry3d expected = base * testing::mdhTcp(q);
    worst = std::max(worst, (world->tcpPose(panda).matrix() - expected.matrix()).cwiseAbs().maxCoeff());
  }
  CHECK(worst < 1e-9);
}

TEST_CASE("the Panda's joint limits and names come from the URDF") {
  SceneBuilder b;
  BodyIndex panda = b.robot("panda", {0, 0, 0});
  auto world = testing::buildWorld(b);
  CHECK(world->jointNames(panda).front() == "panda_joint1");
  CHECK(world->jointLimits(panda)[3].upper == doctest::Approx(-0.0698));
  CHECK(world->jointLimits(panda)[1].max_effort == 87);
  CHECK(world->jointLimits(panda)[6].max_effort == 12);
  CHECK(world->gripperMaxWidth(panda) == doctest::Approx(0.08));
  // The arm starts at q = 0 moved inside the limits.
  CHECK(world->q(panda)[3] == doctest::Approx(-0.0698));
}

TEST_CASE("the ready pose puts the TCP where the fact sheet says, pointing down") {
  SceneBuilder b;
  BodyIndex panda = b.robot("panda", {0, 0, 0});
  auto world = testing::buildWorld(b);
  world->setJointPositions(panda, testing::readyPose());
  Eigen::Isometry3d tcp = world->tcpPose(panda);
  CHECK(tcp.translation().x() == doctest::Approx(0.30689).epsilon(1e-4));
  CHECK(tcp.translation().z() == doctest::Approx(0.48688).epsilon(1e-4));
  CHECK(tcp.linear()(2, 2) == doctest::Approx(-1));
}

TEST_CASE("a snapshot restores bodies, time and commands") {
  SceneBuilder b;
  BodyIndex panda = b.robot("panda", {0, 0, 0});
  b.table();
  BodyIndex a = b.block("a", {0.5, 0.2, 0.1});
  auto world = testing::buildWorld(b);
  world->setJointPositions(panda, testing::readyPose());
  WorldSnapshot start = world->snapshot();
  world->setGripperCommand(panda, 0.0);
  world->advance(0.5);
  double z_after = world->pose(a).translation().z();
  CHECK(z_after == doctest::Approx(0.02).epsilon(0.01));
  world->restore(start);
  CHECK(world->time() == doctest::Approx(start.time()));
  CHECK(world->pose(a).translation().z() == doctest::Approx(0.1));
  CHECK(world->gripperCommand(panda) == doctest::Approx(0.08));
  world->advance(0.5);
  CHECK(world->pose(a).translation().z() == doctest::Approx(z_after).epsilon(1e-6));
}

TEST_CASE("scenes the world cannot simulate are diagnosed") {
  SceneBuilder b;
  b.block("weightless", {0, 0, 0.1}, 0.0);
  RobotModels none;
  DiagnosticSink diags;
  CHECK(World::build(b.domain, b.scene, none, diags) == nullptr);
  REQUIRE(diags.diagnostics().size() == 1);
  CHECK(diags.diagnostics()[0].kind == DiagnosticKind::SceneNotSimulable);
  CHECK(diags.diagnostics()[0].message.find("positive mass") != std::string::npos);
}

}  // namespace
}  // namespace btgc::sim
