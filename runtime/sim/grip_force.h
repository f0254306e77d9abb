// Private to runtime/sim: elastic grips. A hand that closes on an object another hand already
// holds, or on a box away from its grasp point (the end of a long crate), holds it where it is in
// the hand: a stiff 6-DoF spring-damper between the TCP and the object keeps the object's pose in
// the TCP frame. Weld constraints cannot do this in Simbody 3.7 (their frames are fixed when the
// system is built), and two welds on one object would over-constrain the two arms.
#pragma once

#include "runtime/sim/world_impl.h"

namespace btgc::sim {

inline constexpr double kGripStiffness = 3e4;         // N/m
inline constexpr double kGripRotationStiffness = 100;  // N·m/rad

// The spring-damper's spatial force on the robot's hand (about the TCP body's origin, ground
// frame) while it holds its object elastically; zero otherwise. The object gets the opposite.
SimTK::SpatialVec elasticGripForceOnHand(const World::Impl& world, const SimTK::State& state,
                                         const RobotInstance& robot);

class GripForce : public SimTK::Force::Custom::Implementation {
 public:
  explicit GripForce(const World::Impl& world) : world_(world) {}
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const World::Impl& world_;
};

}  // namespace btgc::sim
