// Mobile bases (docs/decisions/012-mobile-base.md): a robot whose URDF root frame moves its base
// link through a planar joint gets a Simbody Planar mobilizer (yaw about z, then x and y in the
// ground frame) at the scene's height, and one controller force for all such bases.
//
// The controller is a PD on (x, y, yaw) with feed-forward M·a*, limited the way a differential
// drive is: the force along the heading by what the two wheel motors can push, the force across
// it by the wheels' side friction, the turning torque by the two wheel forces on their lever.
// Wheels and their floor contact are not simulated; the limits are what is left of them.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "runtime/sim/contact_force.h"
#include "runtime/sim/world_impl.h"

namespace btgc::sim {
namespace {

// Fetch (robot_facts.md 2.3): wheel motors 8.85 N·m [FE] on wheels of radius ~0.0605 m
// (1 / radians_per_meter, [RC]) push at most 146 N each; track width 0.37476 m [FE].
constexpr double kWheelTorque = 8.85;       // N·m
constexpr double kWheelRadius = 0.0605;     // m
constexpr double kHalfTrack = 0.37476 / 2;  // m
constexpr double kDriveForce = 2 * kWheelTorque / kWheelRadius;                // 292.6 N
constexpr double kTurnTorque = 2 * (kWheelTorque / kWheelRadius) * kHalfTrack;  // 54.8 N·m
// The PD saturates the drive force at this error, and the turning torque at this one.
constexpr double kSaturationDistance = 0.01;  // m
constexpr double kSaturationAngle = 0.01;     // rad

double wrapAngle(double a) { return std::remainder(a, 2 * SimTK::Pi); }

class BaseControlForce : public SimTK::Force::Custom::Implementation {
 public:
  explicit BaseControlForce(const World::Impl& world) : world_(world) {}

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobility_forces) const override {
    for (const RobotInstance& robot : world_.robots) {
      if (!robot.base_mobod.isValid()) continue;
      const SimTK::MobilizedBody& base = world_.matter.getMobilizedBody(robot.base_mobod);
      const SimTK::Vec3 q(base.getOneQ(state, 0), base.getOneQ(state, 1), base.getOneQ(state, 2));
      const SimTK::Vec3 u(base.getOneU(state, 0), base.getOneU(state, 1), base.getOneU(state, 2));
      const BaseSetpoint& sp = robot.control.base;
      const double m = robot.base_mass, inertia = robot.base_yaw_inertia;
      const double kp = kDriveForce / kSaturationDistance, kd = 2 * std::sqrt(kp * m);
      const double kp_yaw = kTurnTorque / kSaturationAngle, kd_yaw = 2 * std::sqrt(kp_yaw * inertia);
      double fx = m * sp.acceleration.x + kp * (sp.pose.x - q[1]) + kd * (sp.velocity.x - u[1]);
      double fy = m * sp.acceleration.y + kp * (sp.pose.y - q[2]) + kd * (sp.velocity.y - u[2]);
      double torque = inertia * sp.acceleration.yaw + kp_yaw * wrapAngle(sp.pose.yaw - q[0]) +
                      kd_yaw * (sp.velocity.yaw - u[0]);
      // Along and across the heading: the drive pushes along it, friction holds across it.
      const double c = std::cos(q[0]), s = std::sin(q[0]);
      const double side_limit = world_.options.friction * m * world_.options.gravity;
      double along = std::clamp(c * fx + s * fy, -kDriveForce, kDriveForce);
      double across = std::clamp(-s * fx + c * fy, -side_limit, side_limit);
      torque = std::clamp(torque, -kTurnTorque, kTurnTorque);
      mobility_forces[robot.base_u] += torque;
      mobility_forces[robot.base_u + 1] += c * along - s * across;
      mobility_forces[robot.base_u + 2] += s * along + c * across;
    }
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const World::Impl& world_;
};

const RobotInstance& mobileRobot(const World::Impl& w, BodyIndex robot) {
  const RobotInstance& r = w.robot(robot);
  if (!r.base_mobod.isValid())
    throw std::invalid_argument("robot '" + w.names[robot] + "' has no mobile base");
  return r;
}

PlanarPose planarOf(const model::Pose& pose) {
  return PlanarPose{pose.position[0], pose.position[1], pose.yaw};
}

}  // namespace

SimTK::MobilizedBody addMobileBase(World::Impl& world, RobotInstance& robot,
                                   const model::SceneBody& body,
                                   const SimTK::MassProperties& base_mass) {
  // The planar frame is the ground's, raised to the scene's height; x, y and yaw are the
  // mobilizer's coordinates (set by initMobileBase).
  SimTK::MobilizedBody::Planar base(
      world.matter.updGround(), SimTK::Transform(SimTK::Vec3(0, 0, body.pose.position[2])),
      SimTK::Body::Rigid(base_mass), SimTK::Transform());
  robot.base_mobod = base.getMobilizedBodyIndex();
  robot.control.base = BaseSetpoint{planarOf(body.pose), {}, {}};
  return base;
}

void initMobileBase(World::Impl& world, SimTK::State& state, RobotInstance& robot) {
  if (!robot.base_mobod.isValid()) return;
  const SimTK::MobilizedBody& base = world.matter.getMobilizedBody(robot.base_mobod);
  const PlanarPose& p = robot.control.base.pose;
  base.setOneQ(state, 0, p.yaw);
  base.setOneQ(state, 1, p.x);
  base.setOneQ(state, 2, p.y);
  robot.base_u = base.getFirstUIndex(state);
  world.system.realize(state, SimTK::Stage::Position);
  SimTK::Matrix M;
  world.matter.calcM(state, M);
  robot.base_yaw_inertia = M(robot.base_u, robot.base_u);
  robot.base_mass = M(robot.base_u + 1, robot.base_u + 1);
}

void addBaseController(World::Impl& world) {
  for (const RobotInstance& robot : world.robots)
    if (robot.base_mobod.isValid()) {
      SimTK::Force::Custom(world.forces, new BaseControlForce(world));
      return;
    }
}

bool World::hasMobileBase(BodyIndex robot) const {
  return impl_->robot(robot).base_mobod.isValid();
}

PlanarPose World::basePlanarPose(BodyIndex robot) const {
  const RobotInstance& r = mobileRobot(*impl_, robot);
  const SimTK::MobilizedBody& base = impl_->matter.getMobilizedBody(r.base_mobod);
  const SimTK::State& s = impl_->state();
  return PlanarPose{base.getOneQ(s, 1), base.getOneQ(s, 2), wrapAngle(base.getOneQ(s, 0))};
}

PlanarPose World::basePlanarVelocity(BodyIndex robot) const {
  const RobotInstance& r = mobileRobot(*impl_, robot);
  const SimTK::MobilizedBody& base = impl_->matter.getMobilizedBody(r.base_mobod);
  const SimTK::State& s = impl_->state();
  return PlanarPose{base.getOneU(s, 1), base.getOneU(s, 2), base.getOneU(s, 0)};
}

void World::setBaseSetpoint(BodyIndex robot, const BaseSetpoint& setpoint) {
  mobileRobot(*impl_, robot);
  impl_->robot(robot).control.base = setpoint;
}

const BaseSetpoint& World::baseSetpoint(BodyIndex robot) const {
  return mobileRobot(*impl_, robot).control.base;
}

void World::setBasePose(BodyIndex robot, const PlanarPose& pose) {
  Impl& w = *impl_;
  std::size_t r = w.robotIndex(robot);
  RobotInstance& instance = w.robots[r];
  mobileRobot(w, robot);
  SimTK::State s = w.state();
  w.releaseHandle(s, r);
  const SimTK::MobilizedBody& base = w.matter.getMobilizedBody(instance.base_mobod);
  // Keep the yaw coordinate continuous with the current one (the controller wraps errors).
  const double yaw = base.getOneQ(s, 0) + wrapAngle(pose.yaw - base.getOneQ(s, 0));
  base.setOneQ(s, 0, yaw);
  base.setOneQ(s, 1, pose.x);
  base.setOneQ(s, 2, pose.y);
  for (int i = 0; i < 3; ++i) base.setOneU(s, i, 0);
  w.followHand(s, r);
  w.contact->clearAnchors(s);
  w.system.realize(s, SimTK::Stage::Position);
  instance.control.base = BaseSetpoint{PlanarPose{pose.x, pose.y, yaw}, {}, {}};
  w.reinitialize(s);
}

}  // namespace btgc::sim
