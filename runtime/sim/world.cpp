#include "runtime/sim/world.h"

#include <algorithm>
#include <stdexcept>

#include "runtime/sim/arm_controller.h"
#include "runtime/sim/contact_force.h"
#include "runtime/sim/world_impl.h"

namespace btgc::sim {
namespace {

// Grasps are checked between chunks of at most this much simulated time.
constexpr double kGraspCheckInterval = 0.01;  // s

const std::string kFloorName = "floor";

}  // namespace

Eigen::Isometry3d toEigen(const SimTK::Transform& X) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out.linear()(i, j) = X.R()[i][j];
    out.translation()[i] = X.p()[i];
  }
  return out;
}

SimTK::Transform toSimTK(const Eigen::Isometry3d& X) {
  SimTK::Mat33 R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R[i][j] = X.linear()(i, j);
  return SimTK::Transform(SimTK::Rotation(R), toSimTK(Eigen::Vector3d(X.translation())));
}

// ---------- Impl helpers

void World::Impl::reinitialize(SimTK::State& state) {
  statistics.steps += integrator->getNumStepsTaken();
  statistics.attempts += integrator->getNumStepsAttempted();
  statistics.realizations += integrator->getNumRealizations();
  statistics.restarts += 1;
  integrator->initialize(state);
}

std::size_t World::Impl::robotIndex(BodyIndex body) const {
  if (body >= robot_of_body.size() || !robot_of_body[body])
    throw std::invalid_argument("body " + std::to_string(body) + " is not a robot");
  return *robot_of_body[body];
}
RobotInstance& World::Impl::robot(BodyIndex body) { return robots[robotIndex(body)]; }
const RobotInstance& World::Impl::robot(BodyIndex body) const { return robots[robotIndex(body)]; }

const ObjectInstance& World::Impl::object(BodyIndex body) const {
  auto found = objects.find(body);
  if (found == objects.end())
    throw std::invalid_argument("body " + std::to_string(body) + " is not an object");
  return found->second;
}
ObjectInstance& World::Impl::object(BodyIndex body) {
  return const_cast<ObjectInstance&>(static_cast<const Impl&>(*this).object(body));
}

// ---------- World

World::World(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
World::~World() = default;

std::size_t World::bodyCount() const { return impl_->bodies.size(); }

std::optional<BodyIndex> World::findBody(std::string_view name) const {
  for (BodyIndex i = 0; i < impl_->names.size(); ++i)
    if (impl_->names[i] == name) return i;
  return std::nullopt;
}

const std::string& World::name(BodyIndex body) const {
  return body == kFloor ? kFloorName : impl_->names.at(body);
}
model::BodyRole World::role(BodyIndex body) const { return impl_->bodies.at(body).role; }
const model::Shape& World::shape(BodyIndex body) const { return impl_->bodies.at(body).shape; }
double World::mass(BodyIndex body) const {
  return impl_->objects.count(body) ? impl_->bodies[body].mass : 0.0;
}

std::vector<BodyIndex> World::bodies(model::BodyRole role) const {
  std::vector<BodyIndex> out;
  for (BodyIndex i = 0; i < impl_->bodies.size(); ++i)
    if (impl_->bodies[i].role == role) out.push_back(i);
  return out;
}

double World::floorHeight() const { return impl_->floor_height; }

double World::time() const { return impl_->state().getTime(); }

void World::advance(double dt) {
  if (!(dt > 0)) return;
  SimTK::Integrator& integ = *impl_->integrator;
  const double end = integ.getTime() + dt;
  while (integ.getTime() < end - 1e-12) {
    const double chunk_start = integ.getTime();
    double chunk_end = std::min(end, chunk_start + kGraspCheckInterval);
    while (integ.getTime() < chunk_end - 1e-12) integ.stepTo(chunk_end);
    const double chunk = integ.getTime() - chunk_start;
    impl_->updateGrasps();
    impl_->updateSwitches();
    impl_->updateLiquids(chunk);
    impl_->updateHeat(chunk);
  }
}

void World::settle(double seconds) {
  for (RobotInstance& robot : impl_->robots) {
    robot.control.setpoint.qdot.setZero();
    robot.control.setpoint.qddot.resize(0);
  }
  advance(seconds);
}

// ---------- robots

const RobotModel& World::robotModel(BodyIndex robot) const { return *impl_->robot(robot).model; }
Eigen::Isometry3d World::basePose(BodyIndex robot) const {
  const RobotInstance& r = impl_->robot(robot);
  if (!r.base_mobod.isValid()) return r.base;
  return toEigen(impl_->matter.getMobilizedBody(r.base_mobod).getBodyTransform(impl_->state()));
}
const std::vector<std::string>& World::jointNames(BodyIndex robot) const {
  return impl_->robot(robot).joint_names;
}
const std::vector<JointLimit>& World::jointLimits(BodyIndex robot) const {
  return impl_->robot(robot).limits;
}

Eigen::VectorXd World::q(BodyIndex robot) const {
  const RobotInstance& r = impl_->robot(robot);
  Eigen::VectorXd out(r.arm_mobods.size());
  for (std::size_t i = 0; i < r.arm_mobods.size(); ++i)
    out[i] = impl_->matter.getMobilizedBody(r.arm_mobods[i]).getOneQ(impl_->state(), 0);
  return out;
}

Eigen::VectorXd World::qdot(BodyIndex robot) const {
  const RobotInstance& r = impl_->robot(robot);
  Eigen::VectorXd out(r.arm_mobods.size());
  for (std::size_t i = 0; i < r.arm_mobods.size(); ++i)
    out[i] = impl_->matter.getMobilizedBody(r.arm_mobods[i]).getOneU(impl_->state(), 0);
  return out;
}

void World::setSetpoint(BodyIndex robot, const JointSetpoint& setpoint) {
  RobotInstance& r = impl_->robot(robot);
  const long n = static_cast<long>(r.arm_mobods.size());
  if (setpoint.q.size() != n || (setpoint.qdot.size() != 0 && setpoint.qdot.size() != n) ||
      (setpoint.qddot.size() != 0 && setpoint.qddot.size() != n))
    throw std::invalid_argument("setpoint for '" + impl_->names[robot] + "' needs " +
                                std::to_string(n) + " joint values");
  JointSetpoint& sp = r.control.setpoint;
  sp = setpoint;
  if (sp.qdot.size() == 0) sp.qdot = Eigen::VectorXd::Zero(n);
  for (long i = 0; i < n; ++i) sp.q[i] = std::clamp(sp.q[i], r.limits[i].lower, r.limits[i].upper);
  refreshControlGains(*impl_, impl_->state(), r);
}

const JointSetpoint& World::setpoint(BodyIndex robot) const {
  return impl_->robot(robot).control.setpoint;
}

Eigen::VectorXd World::jointTorques(BodyIndex robot) const {
  const RobotInstance& r = impl_->robot(robot);
  if (r.last_torques.size() != static_cast<long>(r.arm_mobods.size()))
    return Eigen::VectorXd::Zero(r.arm_mobods.size());
  return r.last_torques;
}

Eigen::Isometry3d World::tcpPose(BodyIndex robot) const {
  const RobotInstance& r = impl_->robot(robot);
  if (!r.tcp_mobod.isValid())
    throw std::invalid_argument("robot '" + impl_->names[robot] + "' has no TCP link");
  return toEigen(impl_->matter.getMobilizedBody(r.tcp_mobod).getBodyTransform(impl_->state()));
}

void World::setGripperCommand(BodyIndex robot, double width) {
  RobotInstance& r = impl_->robot(robot);
  RobotControl& control = r.control;
  control.gripper_command = std::clamp(width, 0.0, gripperMaxWidth(robot));
}

double World::gripperCommand(BodyIndex robot) const {
  return impl_->robot(robot).control.gripper_command;
}

double World::gripperWidth(BodyIndex robot) const {
  const RobotInstance& r = impl_->robot(robot);
  double width = 0;
  for (SimTK::MobilizedBodyIndex finger : r.finger_mobods)
    width += impl_->matter.getMobilizedBody(finger).getOneQ(impl_->state(), 0);
  return width;
}

double World::gripperMaxWidth(BodyIndex robot) const {
  double width = 0;
  for (const JointLimit& limit : impl_->robot(robot).finger_limits) width += limit.upper;
  return width;
}

std::optional<BodyIndex> World::heldObject(BodyIndex robot) const {
  return impl_->robot(robot).control.held;
}

void World::releaseWhenTaken(BodyIndex robot) {
  RobotControl& control = impl_->robot(robot).control;
  control.release_when_taken = control.held.has_value();
}

// ---------- objects

Eigen::Isometry3d World::pose(BodyIndex body) const {
  const model::SceneBody& b = impl_->bodies.at(body);
  if (b.role == model::BodyRole::Robot) return basePose(body);
  if (b.role == model::BodyRole::Fixture) return toEigen(scenePose(b.pose));
  return toEigen(
      impl_->matter.getMobilizedBody(impl_->object(body).mobod).getBodyTransform(impl_->state()));
}

BodyVelocity World::velocity(BodyIndex object) const {
  const SimTK::SpatialVec& V =
      impl_->matter.getMobilizedBody(impl_->object(object).mobod).getBodyVelocity(impl_->state());
  BodyVelocity out;
  out.angular = toEigen(V[0]);
  out.linear = toEigen(V[1]);
  return out;
}

Eigen::Vector3d World::graspPoint(BodyIndex object) const {
  return toEigen(impl_->object(object).grasp_point);
}

std::optional<BodyIndex> World::holder(BodyIndex object) const {
  impl_->object(object);  // checks the role
  for (const RobotInstance& robot : impl_->robots)
    if (robot.control.held == object) return robot.body;
  return std::nullopt;
}

std::vector<Contact> World::contacts(BodyIndex object, double tolerance) const {
  impl_->object(object);
  std::vector<Contact> out;
  const std::vector<ContactSolid>& solids = impl_->solids;
  for (const ContactPoint& c :
       findContactPoints(solids, impl_->matter, impl_->state(), std::max(tolerance, 0.0))) {
    BodyIndex probe = solids[c.probe_solid].body, target = solids[c.target_solid].body;
    if (probe != object && target != object) continue;
    BodyIndex other = probe == object ? target : probe;
    Eigen::Vector3d normal = toEigen(c.normal) * (probe == object ? 1.0 : -1.0);
    auto it = std::find_if(out.begin(), out.end(), [&](const Contact& k) { return k.other == other; });
    if (it == out.end()) {
      Contact fresh;
      fresh.other = other;
      fresh.normal = Eigen::Vector3d::Zero();
      fresh.max_depth = -std::numeric_limits<double>::infinity();
      out.push_back(fresh);
      it = out.end() - 1;
    }
    double force = impl_->options.contact_stiffness * solids[c.probe_solid].point_weight *
                   std::max(c.depth, 0.0);
    it->normal += normal;
    it->centre = (it->centre * it->points + toEigen(c.point)) / (it->points + 1);
    it->points += 1;
    it->normal_force += force;
    it->max_depth = std::max(it->max_depth, c.depth);
  }
  for (Contact& c : out) c.normal.normalize();
  return out;
}

std::vector<World::Solid> World::solids() const {
  std::vector<Solid> out;
  for (const ContactSolid& solid : impl_->solids) {
    if (solid.volume == ContactSolid::Volume::HalfSpace) continue;
    Solid s;
    s.body = solid.body;
    s.sphere = solid.volume == ContactSolid::Volume::Sphere;
    s.pose = toEigen(solid.mobod == SimTK::GroundIndex
                         ? solid.X_BS
                         : impl_->matter.getMobilizedBody(solid.mobod).getBodyTransform(
                               impl_->state()) * solid.X_BS);
    s.half_extents = toEigen(solid.half_extents);
    out.push_back(s);
  }
  return out;
}

// ---------- scenario set-up

void World::setObjectPose(BodyIndex object, const Eigen::Isometry3d& pose) {
  Impl& w = *impl_;
  const ObjectInstance& o = w.object(object);
  SimTK::State s = w.state();
  for (std::size_t r = 0; r < w.robots.size(); ++r)
    if (w.robots[r].control.held == object) w.unweldInState(s, r);
  const SimTK::MobilizedBody& body = w.matter.getMobilizedBody(o.mobod);
  body.setQToFitTransform(s, toSimTK(pose));
  body.setUToFitVelocity(s, SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
  w.contact->clearAnchors(s);
  w.reinitialize(s);
}

void World::setJointPositions(BodyIndex robot, const Eigen::VectorXd& q) {
  Impl& w = *impl_;
  std::size_t r = w.robotIndex(robot);
  RobotInstance& instance = w.robots[r];
  if (q.size() != static_cast<long>(instance.arm_mobods.size()))
    throw std::invalid_argument("setJointPositions for '" + w.names[robot] + "' needs " +
                                std::to_string(instance.arm_mobods.size()) + " joint values");
  SimTK::State s = w.state();
  w.releaseHandle(s, r);
  Eigen::VectorXd clamped = q;
  for (std::size_t i = 0; i < instance.arm_mobods.size(); ++i) {
    clamped[i] = std::clamp(q[i], instance.limits[i].lower, instance.limits[i].upper);
    const SimTK::MobilizedBody& body = w.matter.getMobilizedBody(instance.arm_mobods[i]);
    body.setOneQ(s, 0, clamped[i]);
    body.setOneU(s, 0, 0);
  }
  w.followHand(s, r);
  w.contact->clearAnchors(s);
  w.system.realize(s, SimTK::Stage::Position);
  instance.control.setpoint = JointSetpoint{clamped, Eigen::VectorXd::Zero(q.size()), {}};
  refreshControlGains(w, s, instance);
  w.reinitialize(s);
}

void World::placeInHand(BodyIndex robot, BodyIndex object, double yaw) {
  Impl& w = *impl_;
  std::size_t r = w.robotIndex(robot);
  if (!w.robots[r].tcp_mobod.isValid())
    throw std::invalid_argument("robot '" + w.names[robot] + "' has no TCP link");
  SimTK::State s = w.state();
  for (std::size_t other = 0; other < w.robots.size(); ++other)
    if (w.robots[other].control.held == object) w.unweldInState(s, other);
  w.unweldInState(s, r);
  w.weldInState(s, r, object, yaw);
  RobotInstance& instance = w.robots[r];
  double half = instance.control.held_width / 2;
  for (std::size_t i = 0; i < instance.finger_mobods.size(); ++i) {
    const SimTK::MobilizedBody& finger = w.matter.getMobilizedBody(instance.finger_mobods[i]);
    finger.setOneQ(s, 0, std::clamp(half, instance.finger_limits[i].lower, instance.finger_limits[i].upper));
    finger.setOneU(s, 0, 0);
  }
  instance.control.gripper_command = instance.control.held_width;
  instance.control.width_at_last_check = instance.control.held_width;
  w.contact->clearAnchors(s);
  w.reinitialize(s);
}

void World::gripWhereItIs(BodyIndex robot, BodyIndex object) {
  Impl& w = *impl_;
  std::size_t r = w.robotIndex(robot);
  if (!w.robots[r].tcp_mobod.isValid())
    throw std::invalid_argument("robot '" + w.names[robot] + "' has no TCP link");
  SimTK::State s = w.state();
  w.unweldInState(s, r);
  w.system.realize(s, SimTK::Stage::Position);
  const double width = w.widthBetweenFingers(s, r, object);
  RobotInstance& instance = w.robots[r];
  for (std::size_t i = 0; i < instance.finger_mobods.size(); ++i) {
    const SimTK::MobilizedBody& finger = w.matter.getMobilizedBody(instance.finger_mobods[i]);
    finger.setOneQ(s, 0, std::clamp(width / 2, instance.finger_limits[i].lower, instance.finger_limits[i].upper));
    finger.setOneU(s, 0, 0);
  }
  w.contact->clearAnchors(s);
  w.reinitialize(s);
  // After reinitialize, which keeps the grips: the elastic grip reads the poses as they are now.
  w.gripElastically(r, object, width);
  instance.control.gripper_command = width;
  instance.control.width_at_last_check = width;
}

WorldStatistics World::statistics() const {
  WorldStatistics out = impl_->statistics;
  out.steps += impl_->integrator->getNumStepsTaken();
  out.attempts += impl_->integrator->getNumStepsAttempted();
  out.realizations += impl_->integrator->getNumRealizations();
  return out;
}

// ---------- snapshots

struct WorldSnapshot::Data {
  SimTK::State state;
  std::vector<RobotControl> controls;
  std::map<BodyIndex, FixtureState> switches;
  std::map<BodyIndex, VesselState> vessels;
  double spilled = 0;
  std::map<BodyIndex, double> heat;
};

double WorldSnapshot::time() const { return data_ ? data_->state.getTime() : 0.0; }

WorldSnapshot World::snapshot() const {
  auto data = std::make_shared<WorldSnapshot::Data>();
  data->state = impl_->state();
  for (const RobotInstance& robot : impl_->robots) data->controls.push_back(robot.control);
  data->switches = impl_->switches;
  data->vessels = impl_->vessels;
  data->spilled = impl_->spilled;
  data->heat = impl_->heat;
  WorldSnapshot out;
  out.data_ = std::move(data);
  return out;
}

void World::restore(const WorldSnapshot& snapshot) {
  if (!snapshot.data_ || snapshot.data_->controls.size() != impl_->robots.size())
    throw std::invalid_argument("snapshot is empty or from another world");
  for (std::size_t r = 0; r < impl_->robots.size(); ++r)
    impl_->robots[r].control = snapshot.data_->controls[r];
  impl_->switches = snapshot.data_->switches;
  impl_->vessels = snapshot.data_->vessels;
  impl_->spilled = snapshot.data_->spilled;
  impl_->heat = snapshot.data_->heat;
  SimTK::State s = snapshot.data_->state;
  impl_->reinitialize(s);
}

}  // namespace btgc::sim
