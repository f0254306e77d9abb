// Test helpers: scenes built in code (no .btg front end needed) and worlds built from them.
#pragma once

#include <memory>
#include <string>

#include "runtime/sim/world.h"

namespace btgc::sim::testing {

std::string pandaUrdfPath();
std::string fetchUrdfPath();  // stdlib/robots/fetch.urdf: a mobile base, torso and 7-DoF arm

// A domain that only interns names, and a scene under construction.
struct SceneBuilder {
  model::Domain domain;
  model::Scene scene;

  BodyIndex robot(const std::string& name, const model::Vec3& at, double yaw = 0);
  BodyIndex fetch(const std::string& name, const model::Vec3& at, double yaw = 0);
  BodyIndex box(const std::string& name, model::BodyRole role, const model::Vec3& size,
                const model::Vec3& at, double mass = 0, double yaw = 0);
  BodyIndex fixtureBox(const std::string& name, const model::Vec3& size, const model::Vec3& at) {
    return box(name, model::BodyRole::Fixture, size, at);
  }
  BodyIndex block(const std::string& name, const model::Vec3& at, double mass = 0.1,
                  double edge = 0.04) {
    return box(name, model::BodyRole::Object, {edge, edge, edge}, at, mass);
  }
  // An articulated fixture from stdlib/robots/fixtures/<file> (e.g. "cabinet.urdf").
  BodyIndex urdfFixture(const std::string& name, const std::string& file, const model::Vec3& at,
                        double yaw = 0);
  // Declares a keypoint on a body (body-frame offset), as a scene's `keypoint k = (...)`.
  void keypoint(BodyIndex body, const std::string& name, const model::Vec3& offset) {
    scene.bodies[body].keypoints.emplace_back(domain.symbols.intern(name), offset);
  }
  // The blocks.btg table: a 1.0 x 1.2 x 0.04 m slab whose top is at z = 0.
  BodyIndex table() { return fixtureBox("table", {1.0, 1.2, 0.04}, {0.5, 0, -0.02}); }
};

// Loads the scene's robots and builds the world; throws std::runtime_error on diagnostics.
std::unique_ptr<World> buildWorld(const SceneBuilder& builder, const WorldOptions& options = {});

// A Panda posture with the hand pointing down in front of the robot.
Eigen::VectorXd readyPose();

// The Panda's TCP in its base frame from the modified-DH table of Franka's documentation,
// independent of the URDF.
Eigen::Isometry3d mdhTcp(const Eigen::VectorXd& q);

// A planar posture (q1 = q3 = q5 = 0, q7 = pi/4) with the hand pointing down and the TCP at
// (x, 0, z) in the base frame, by Newton's method on q2 and q4 from the ready pose.
Eigen::VectorXd handDownAt(double x, double z);

// The same with the TCP at (x, y, z) in the base frame: joint 1 turns towards the point and
// joint 7 turns back so that the hand's x axis stays along the base's x axis.
Eigen::VectorXd handDownAbove(double x, double y, double z);

// The Fetch's TCP in its base frame from the joint table of robot_facts.md 2.5 (torso, then
// the seven arm joints; the TCP at gripper_link's origin, z along its x), independent of the
// URDF.
Eigen::Isometry3d fetchTableTcp(const Eigen::VectorXd& q);

// Minimum-jerk interpolation: the setpoint at time t of a move from `from` to `to` lasting T.
JointSetpoint minimumJerk(const Eigen::VectorXd& from, const Eigen::VectorXd& to, double t,
                          double T);

}  // namespace btgc::sim::testing
