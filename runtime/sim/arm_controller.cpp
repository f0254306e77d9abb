#include "runtime/sim/arm_controller.h"

#include <algorithm>
#include <cmath>

#include "runtime/sim/grip_force.h"

namespace btgc::sim {
namespace {

constexpr double kFingerPositionGain = 20;  // 1/s: desired finger speed per metre of error
constexpr double kFingerVelocityGain = 3;   // N·s/m

double clamp(double value, double limit) { return std::clamp(value, -limit, limit); }

}  // namespace

void refreshControlGains(const World::Impl& world, const SimTK::State& state, RobotInstance& robot) {
  // Only the arm's diagonal entries of M are needed: one M·e_u product per joint costs a tree
  // pass each, where the whole of M (calcM) costs one per mobility of the world, objects and all.
  SimTK::Vector unit(state.getNU(), 0.0), column;
  std::size_t n = robot.arm_mobods.size();
  robot.control.kp.resize(n);
  robot.control.kd.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    int u = robot.arm_u[i];
    unit[u] = 1;
    world.matter.multiplyByM(state, unit, column);
    unit[u] = 0;
    double inertia = std::max(column[u], 1e-4);
    robot.control.kp[i] = robot.limits[i].max_effort / kSaturationError;
    robot.control.kd[i] = 2 * std::sqrt(robot.control.kp[i] * inertia);
  }
}

void ArmControlForce::calcForce(const SimTK::State& state,
                                SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                SimTK::Vector_<SimTK::Vec3>&,
                                SimTK::Vector& mobility_forces) const {
  const SimTK::SimbodyMatterSubsystem& matter = world_.matter;
  SimTK::Vector_<SimTK::SpatialVec>& applied = applied_;
  applied = world_.gravity->getBodyForces(state);
  SimTK::Vector& known_udot = known_udot_;
  known_udot.resize(state.getNU());
  known_udot = 0.0;
  no_mobility_forces_.resize(state.getNU());
  no_mobility_forces_ = 0.0;

  for (const RobotInstance& robot : world_.robots) {
    if (robot.control.held && robot.control.elastic_grip && robot.tcp_mobod.isValid()) {
      // What the grip's spring pulls on the hand with (a wrist force sensor's reading): with two
      // hands on one object the load each carries is not simply its share of the weight (the
      // grips also hold the object's orientation), and the servos settled a centimetre short.
      applied[robot.tcp_mobod] += elasticGripForceOnHand(world_, state, robot);
    } else if (robot.control.held && robot.tcp_mobod.isValid()) {
      // The held object's weight, as if applied to the hand at the object's mass centre.
      const ObjectInstance& object = world_.object(*robot.control.held);
      const SimTK::MobilizedBody& body = matter.getMobilizedBody(object.mobod);
      const SimTK::MobilizedBody& tcp = matter.getMobilizedBody(robot.tcp_mobod);
      // Two hands holding one object (a crate by its ends) share its weight as forces at their
      // grips, like the two supports of a beam: each compensates its share at its own TCP.
      const int holders = std::max(world_.holderCount(*robot.control.held), 1);
      SimTK::Vec3 weight(0, 0, -body.getBodyMass(state) * world_.options.gravity / holders);
      SimTK::Vec3 arm = holders > 1 ? SimTK::Vec3(0)
                                    : body.findMassCenterLocationInGround(state) -
                                          tcp.getBodyOriginLocation(state);
      applied[robot.tcp_mobod] += SimTK::SpatialVec(arm % weight, weight);
    }
    if (robot.control.setpoint.qddot.size() == static_cast<long>(robot.arm_mobods.size()))
      for (std::size_t i = 0; i < robot.arm_mobods.size(); ++i)
        known_udot[robot.arm_u[i]] = robot.control.setpoint.qddot[i];
  }
  SimTK::Vector& residual = residual_;
  matter.calcResidualForceIgnoringConstraints(state, no_mobility_forces_, applied, known_udot,
                                              residual);

  for (const RobotInstance& robot : world_.robots) {
    std::size_t n = robot.arm_mobods.size();
    robot.last_torques.resize(static_cast<long>(n));
    for (std::size_t i = 0; i < n; ++i) {
      const SimTK::MobilizedBody& body = matter.getMobilizedBody(robot.arm_mobods[i]);
      int u = robot.arm_u[i];
      double q = body.getOneQ(state, 0), qdot = state.getU()[u];
      double tau = residual[u] + robot.control.kp[i] * (robot.control.setpoint.q[i] - q) +
                   robot.control.kd[i] * (robot.control.setpoint.qdot[i] - qdot);
      tau = clamp(tau, robot.limits[i].max_effort);
      robot.last_torques[i] = tau;
      mobility_forces[u] += tau;
    }
    double width = robot.control.held || robot.control.held_handle ? robot.control.held_width
                                                                     : robot.control.gripper_command;
    for (std::size_t i = 0; i < robot.finger_mobods.size(); ++i) {
      const SimTK::MobilizedBody& body = matter.getMobilizedBody(robot.finger_mobods[i]);
      const JointLimit& limit = robot.finger_limits[i];
      int u = robot.finger_u[i];
      double target = std::clamp(width / 2, limit.lower, limit.upper);
      double speed = clamp(kFingerPositionGain * (target - body.getOneQ(state, 0)), limit.max_velocity);
      double force = residual[u] + kFingerVelocityGain * (speed - state.getU()[u]);
      mobility_forces[u] += clamp(force, limit.max_effort);
    }
  }
}

}  // namespace btgc::sim
