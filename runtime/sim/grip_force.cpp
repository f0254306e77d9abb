#include "runtime/sim/grip_force.h"

#include <algorithm>
#include <cmath>

namespace btgc::sim {

namespace {

struct GripWrench {
  SimTK::SpatialVec on_object;  // about the object's origin
  SimTK::SpatialVec on_hand;    // about the TCP's origin
};

GripWrench elasticGrip(const World::Impl& world, const SimTK::State& state,
                       const RobotInstance& robot) {
  const RobotControl& control = robot.control;
  const SimTK::SimbodyMatterSubsystem& matter = world.matter;
  const SimTK::MobilizedBody& tcp = matter.getMobilizedBody(robot.tcp_mobod);
  const SimTK::MobilizedBody& body = matter.getMobilizedBody(world.object(*control.held).mobod);
  const SimTK::Transform& X_GT = tcp.getBodyTransform(state);
  const SimTK::Transform& X_GO = body.getBodyTransform(state);
  const SimTK::Transform X_GO_wanted = X_GT * *control.elastic_grip;
  // Damping near critical for the object's own mass (and a 1 cm radius of gyration).
  const double mass = std::max(body.getBodyMass(state), 0.05);
  const double damping = 2 * std::sqrt(kGripStiffness * mass);
  const double rotation_damping = 2 * std::sqrt(kGripRotationStiffness * mass * 1e-2);

  const SimTK::Vec3 p = X_GO.p();
  const SimTK::SpatialVec& V_T = tcp.getBodyVelocity(state);
  const SimTK::SpatialVec& V_O = body.getBodyVelocity(state);
  const SimTK::Vec3 v_wanted = V_T[1] + V_T[0] % (p - X_GT.p());
  const SimTK::Vec3 force = kGripStiffness * (X_GO_wanted.p() - p) + damping * (v_wanted - V_O[1]);
  const SimTK::Vec4 angle_axis = (X_GO_wanted.R() * ~X_GO.R()).convertRotationToAngleAxis();
  const SimTK::Vec3 rotation_error =
      angle_axis[0] * SimTK::Vec3(angle_axis[1], angle_axis[2], angle_axis[3]);
  const SimTK::Vec3 torque =
      kGripRotationStiffness * rotation_error + rotation_damping * (V_T[0] - V_O[0]);
  // Equal and opposite on the hand, applied at the same point.
  return {SimTK::SpatialVec(torque, force),
          SimTK::SpatialVec(-torque - (p - X_GT.p()) % force, -force)};
}

}  // namespace

SimTK::SpatialVec elasticGripForceOnHand(const World::Impl& world, const SimTK::State& state,
                                         const RobotInstance& robot) {
  if (!robot.control.held || !robot.control.elastic_grip) return SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0));
  return elasticGrip(world, state, robot).on_hand;
}

void GripForce::calcForce(const SimTK::State& state,
                          SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                          SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  for (const RobotInstance& robot : world_.robots) {
    if (!robot.control.held || !robot.control.elastic_grip) continue;
    const GripWrench w = elasticGrip(world_, state, robot);
    body_forces[world_.object(*robot.control.held).mobod] += w.on_object;
    body_forces[robot.tcp_mobod] += w.on_hand;
  }
}

}  // namespace btgc::sim
