// The Fetch model and its mobile base: the loader's view of stdlib/robots/fetch.urdf, forward
// kinematics against the published joint table, and the base controller driving the base.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include <urdf_model/model.h>

#include "runtime/sim/robot_model.h"
#include "runtime/sim/test_scenes.h"
#include "runtime/sim/world.h"

namespace btgc::sim {
namespace {

using testing::SceneBuilder;

TEST_CASE("the stdlib Fetch loads: a planar base, the torso and arm to the TCP, two fingers") {
  RealFileSystem fs;
  SourceMap sources;
  DiagnosticSink diags;
  auto robot = loadRobotModel(testing::fetchUrdfPath(), fs, sources, diags);
  for (const Diagnostic& d : diags.diagnostics()) FAIL_CHECK(d.message);
  REQUIRE(robot);
  CHECK(robot->base_joint == "base_planar");
  CHECK(robot->root_link == "base_link");
  CHECK(robot->tcp_link == "tcp");
  CHECK(robot->arm_joints ==
        std::vector<std::string>{"torso_lift_joint", "shoulder_pan_joint", "shoulder_lift_joint",
                                 "upperarm_roll_joint", "elbow_flex_joint", "forearm_roll_joint",
                                 "wrist_flex_joint", "wrist_roll_joint"});
  CHECK(robot->gripper_joints ==
        std::vector<std::string>{"r_gripper_finger_joint", "l_gripper_finger_joint"});
  CHECK(robot->urdf->getJoint("torso_lift_joint")->limits->upper == doctest::Approx(0.38615));
  // Every finger inertia is a valid one (the published file's are degenerate).
  for (const char* finger : {"r_gripper_finger_link", "l_gripper_finger_link"}) {
    const urdf::Inertial& in = *robot->urdf->getLink(finger)->inertial;
    CHECK(in.ixx > 0);
    CHECK(in.iyy > 0);
    CHECK(in.izz > 0);
    CHECK(in.ixx + in.iyy >= in.izz);
    CHECK(in.iyy + in.izz >= in.ixx);
    CHECK(in.izz + in.ixx >= in.iyy);
  }
}

// A root frame, a planar joint and a base; `extra` is spliced in.
std::string planarRobot(const std::string& joint_attributes, const std::string& extra = "") {
  return "<robot name=\"r\">\n"
         "  <link name=\"odom\"/>\n"
         "  <link name=\"base\"><inertial><mass value=\"1\"/>"
         "<inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n"
         "  <joint name=\"drive\" type=\"planar\"><parent link=\"odom\"/><child link=\"base\"/>" +
         joint_attributes + "</joint>\n" + extra + "</robot>\n";
}

std::string firstCode(const std::string& text, std::shared_ptr<const RobotModel>* out = nullptr) {
  SourceMap sources;
  DiagnosticSink diags;
  FileId file = sources.add("r.urdf", text);
  auto robot = parseRobotModel(file, sources, diags);
  if (out) *out = robot;
  return diags.diagnostics().empty() ? "" : info(diags.diagnostics()[0].kind).code;
}

TEST_CASE("a planar joint is a mobile base only out of the root, about z") {
  std::shared_ptr<const RobotModel> robot;
  CHECK(firstCode(planarRobot("<axis xyz=\"0 0 1\"/>"), &robot).empty());
  REQUIRE(robot);
  CHECK(robot->base_joint == "drive");
  CHECK(robot->root_link == "base");
  CHECK(firstCode(planarRobot("<axis xyz=\"1 0 0\"/>")) == "E065");  // not the floor plane
  CHECK(firstCode(planarRobot("")) == "E065");                      // urdfdom's default axis is x
  // A second joint out of the root frame: the base would not be the only thing it carries.
  CHECK(firstCode(planarRobot("<axis xyz=\"0 0 1\"/>",
                              "  <link name=\"post\"/><joint name=\"p\" type=\"fixed\">"
                              "<parent link=\"odom\"/><child link=\"post\"/></joint>\n")) ==
        "E065");
}

TEST_CASE("Fetch forward kinematics in the world match the published joint table") {
  SceneBuilder b;
  BodyIndex fetch = b.fetch("fetch", {1.0, -0.5, 0}, 0.7);
  auto world = testing::buildWorld(b);
  REQUIRE(world->hasMobileBase(fetch));
  const PlanarPose start = world->basePlanarPose(fetch);
  CHECK(start.x == doctest::Approx(1.0));
  CHECK(start.y == doctest::Approx(-0.5));
  CHECK(start.yaw == doctest::Approx(0.7));
  std::mt19937_64 rng(5);
  const std::vector<JointLimit>& limits = world->jointLimits(fetch);
  REQUIRE(limits.size() == 8);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q(8);
    for (int i = 0; i < 8; ++i) {
      double lo = std::isfinite(limits[i].lower) ? limits[i].lower : -M_PI;
      double hi = std::isfinite(limits[i].upper) ? limits[i].upper : M_PI;
      q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    PlanarPose base{std::uniform_real_distribution<double>(-2, 2)(rng),
                    std::uniform_real_distribution<double>(-2, 2)(rng),
                    std::uniform_real_distribution<double>(-M_PI, M_PI)(rng)};
    world->setBasePose(fetch, base);
    world->setJointPositions(fetch, q);
    const Eigen::Isometry3d expected = Eigen::Translation3d(base.x, base.y, 0) *
                                       Eigen::AngleAxisd(base.yaw, Eigen::Vector3d::UnitZ()) *
                                       testing::fetchTableTcp(q);
    CHECK((world->tcpPose(fetch).matrix() - expected.matrix()).cwiseAbs().maxCoeff() < 1e-9);
    CHECK((world->basePose(fetch).translation() - Eigen::Vector3d(base.x, base.y, 0)).norm() <
          1e-12);
  }
  // All joints at zero: the gripper_link origin at (1.12810, 0, 0.78601) in the base frame
  // (robot_facts.md 2.5, derived positions).
  CHECK((testing::fetchTableTcp(Eigen::VectorXd::Zero(8)).translation() -
         Eigen::Vector3d(1.12810, 0, 0.78601))
            .norm() < 1e-5);
}

TEST_CASE("the base controller drives the base to its setpoint and the arm holds still") {
  SceneBuilder b;
  BodyIndex fetch = b.fetch("fetch", {0, 0, 0});
  auto world = testing::buildWorld(b);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(8);
  q << 0.1, 1.32, 1.40, -0.2, 1.72, 0.0, 1.66, 0.0;  // arm folded in over the base
  world->setJointPositions(fetch, q);
  world->settle(0.5);
  const PlanarPose rest = world->basePlanarPose(fetch);
  CHECK(std::hypot(rest.x, rest.y) < 1e-3);  // holding still: the arm's weight moves nothing
  // A step in the setpoint: the drive force saturates at 293 N, so the base gets there within
  // a few seconds, and the arm stays folded.
  world->setBaseSetpoint(fetch, BaseSetpoint{PlanarPose{0.3, 0.1, 0.5}, {}, {}});
  world->advance(4.0);
  const PlanarPose there = world->basePlanarPose(fetch);
  CHECK(there.x == doctest::Approx(0.3).epsilon(0.01));
  CHECK(there.y == doctest::Approx(0.1).epsilon(0.01));
  CHECK(there.yaw == doctest::Approx(0.5).epsilon(0.01));
  CHECK((world->q(fetch) - q).cwiseAbs().maxCoeff() < 0.02);
  // Snapshots carry the base's setpoint and pose.
  WorldSnapshot snap = world->snapshot();
  world->setBaseSetpoint(fetch, BaseSetpoint{PlanarPose{-1, 0, 0}, {}, {}});
  world->advance(0.5);
  world->restore(snap);
  CHECK(world->basePlanarPose(fetch).x == doctest::Approx(there.x));
  CHECK(world->baseSetpoint(fetch).pose.x == doctest::Approx(0.3));
}

}  // namespace
}  // namespace btgc::sim
