// Private to runtime/sim: the joint-space controller of every robot, as one Simbody force.
//
// Arm joints: τ = clamp(τ_id + Kp·(q* − q) + Kd·(q̇* − q̇), ±effort), where τ_id is the inverse
// dynamics of the arm alone (gravity, Coriolis, M·q̈*) plus the weight of a held object, from
// calcResidualForceIgnoringConstraints. Kp makes the torque saturate at a position error of
// kSaturationError; Kd is critical damping from the mass matrix's diagonal (refreshed at every
// setpoint). Because of the clamp an arm cannot hold what its motors cannot: a payload too heavy
// for one arm sags, physically.
// Fingers: a velocity servo towards half the commanded width (or the held object's width),
// limited to the URDF finger velocity and effort. Fingers do not collide; they are for show and
// for the geometric grasp test.
#pragma once

#include "runtime/sim/world_impl.h"

namespace btgc::sim {

inline constexpr double kSaturationError = 0.145;  // rad: 87 N·m at Kp = 600 N·m/rad

class ArmControlForce : public SimTK::Force::Custom::Implementation {
 public:
  ArmControlForce(const World::Impl& world) : world_(world) {}
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const World::Impl& world_;
  // Scratch space reused by every evaluation (forces are evaluated thousands of times a second).
  mutable SimTK::Vector_<SimTK::SpatialVec> applied_;
  mutable SimTK::Vector known_udot_, no_mobility_forces_, residual_;
};

// Kp from the effort limits and Kd from the mass matrix at the robot's current configuration.
void refreshControlGains(const World::Impl& world, const SimTK::State& state, RobotInstance& robot);

}  // namespace btgc::sim
