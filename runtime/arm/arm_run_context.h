// The per-run state the primitives share: which world they act on, the tuning they use, and each
// robot's kinematic chain (built from its URDF on first use and checked against the world's
// joint order). Everything mutable about a run lives here or in its steps; the policy templates,
// the chains' robot models and the registry are immutable and shared.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "runtime/arm/motion_planner.h"
#include "runtime/sim/world.h"

namespace btgc::arm {

struct ArmOptions {
  MotionOptions motion;
  double control_period = 0.01;         // s between setpoint updates (100 Hz)
  double settle_time = 1.0;             // s a hand motion may take after its trajectory ends
  double position_tolerance = 0.005;    // m: a hand motion has arrived when this close ...
  double orientation_tolerance = 0.05;  // rad (~3°) ... and this well aligned ...
  double arrival_speed = 0.05;          // rad/s ... and every joint slower than this
  double blocked_joint_error = 0.2;     // rad of tracking error that means the arm is blocked
  double gripper_timeout = 2.0;         // s for open/close to finish
  double gripper_stall_time = 0.15;     // s without finger motion that ends open/close
  // The physics stalls when bodies are pressed into each other so hard that the integrator
  // takes ever smaller steps: a trial then crawls for many minutes of wall time through seconds
  // of world time. Counting the integrator's attempted steps per second of world time catches it
  // deterministically (a wall clock would make outcomes depend on the machine). Measured over
  // windows of `stall_window` s of world time; 0 disables the check. In the Simbody sweeps of
  // every example (session 17) ordinary trials peaked at 75,000 steps per second (two arms
  // lifting a box), and the two that crawled at 1.34 and 1.37 million.
  double stall_window = 0.5;
  double max_integrator_rate = 150000;  // attempted steps per second of world time
};

// One robot's kinematics in the world: the chain from its URDF root to its TCP, and where the
// root sits in the world.
struct Arm {
  sim::BodyIndex robot = 0;
  KinematicChain chain;
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();

  Eigen::Isometry3d toBase(const Eigen::Isometry3d& world_pose) const {
    return base.inverse() * world_pose;
  }
};

class ArmRunContext {
 public:
  explicit ArmRunContext(const ArmOptions& options = {}) : options_(options) {}
  const ArmOptions& options() const { return options_; }
  // The arm of `robot`; nullptr and *error when the body is not a robot with a TCP whose chain
  // matches the world's joints.
  const Arm* arm(const sim::World& world, sim::BodyIndex robot, std::string* error);

 private:
  // A mobile robot's arm: the base where it is now, the torso held at its height.
  void refreshMobileArm(const sim::World& world, Arm& arm) const;

  ArmOptions options_;
  std::map<sim::BodyIndex, std::unique_ptr<Arm>> arms_;
  std::map<sim::BodyIndex, KinematicChain> mobile_chains_;  // with the torso free
};

}  // namespace btgc::arm
