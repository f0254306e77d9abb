#include "runtime/arm/arm_run_context.h"

#include <doctest/doctest.h>

#include <random>

#include "runtime/sim/test_scenes.h"

namespace btgc::arm {
namespace {

using sim::testing::SceneBuilder;

TEST_CASE("a robot's chain agrees with the simulated TCP, wherever the robot stands") {
  SceneBuilder b;
  const sim::BodyIndex panda = b.robot("panda", {0.2, -0.3, 0.1}, 0.7);
  const sim::BodyIndex table = b.table();
  auto world = sim::testing::buildWorld(b);
  ArmRunContext context;
  std::string error;
  const Arm* arm = context.arm(*world, panda, &error);
  REQUIRE_MESSAGE(arm, error);
  CHECK(arm->chain.dof() == 7);
  CHECK(context.arm(*world, panda, &error) == arm);  // built once per run

  std::mt19937_64 rng(9);
  double worst = 0;
  for (int k = 0; k < 50; ++k) {
    JointVector q(7);
    for (int i = 0; i < 7; ++i)
      q[i] = std::uniform_real_distribution<double>(arm->chain.joints()[i].lower,
                                                    arm->chain.joints()[i].upper)(rng);
    world->setJointPositions(panda, q);
    const Eigen::Matrix4d diff =
        (arm->base * arm->chain.tipPose(q)).matrix() - world->tcpPose(panda).matrix();
    worst = std::max(worst, diff.cwiseAbs().maxCoeff());
  }
  CHECK(worst < 1e-9);

  CHECK_FALSE(context.arm(*world, table, &error));
  CHECK(error == "'table' is not a robot");
}

}  // namespace
}  // namespace btgc::arm
