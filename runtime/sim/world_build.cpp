// Building the Simbody system of a World from a scene: robots from their URDF models, fixtures
// as static contact solids, objects as free bodies, the contact and control forces, and the
// disabled grasp welds (Simbody fixes constraint frames when the topology is realized).
#include <algorithm>
#include <cmath>
#include <limits>

#include <urdf_model/model.h>

#include "runtime/sim/arm_controller.h"
#include "runtime/sim/bins.h"
#include "runtime/sim/contact_force.h"
#include "runtime/sim/grip_force.h"
#include "runtime/sim/world_impl.h"

namespace btgc::sim {
namespace {

using model::Shape;

// A joint limit holds the full effort within this much penetration (rad or m).
constexpr double kStopCompliance = 0.01;
constexpr double kStopDissipation = 1.0;  // 1/(rad/s), Hunt–Crossley-like
// A link that moves but has no inertial gets this much mass, so the mass matrix stays regular.
constexpr double kMinimumLinkMass = 1e-4;
constexpr double kMaxStepSize = 0.002;  // s

SimTK::Transform toTransform(const urdf::Pose& pose) {
  SimTK::Quaternion q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  return SimTK::Transform(SimTK::Rotation(q),
                          SimTK::Vec3(pose.position.x, pose.position.y, pose.position.z));
}

SimTK::MassProperties linkMassProperties(const urdf::Link& link, bool moving) {
  if (!link.inertial) {
    if (!moving) return SimTK::MassProperties(0, SimTK::Vec3(0), SimTK::Inertia(0));
    return SimTK::MassProperties(kMinimumLinkMass, SimTK::Vec3(0),
                                 SimTK::Inertia(kMinimumLinkMass * 1e-4));
  }
  const urdf::Inertial& in = *link.inertial;
  SimTK::Transform X_LC = toTransform(in.origin);
  SimTK::Inertia I_C(in.ixx, in.iyy, in.izz, in.ixy, in.ixz, in.iyz);
  // Re-express about the link origin in link axes, as Simbody's MassProperties wants.
  SimTK::Inertia I_L = I_C.reexpress(~X_LC.R()).shiftFromMassCenter(-X_LC.p(), in.mass);
  return SimTK::MassProperties(in.mass, X_LC.p(), I_L);
}

bool isMoving(const urdf::Joint& joint) {
  return joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS ||
         joint.type == urdf::Joint::PRISMATIC;
}

}  // namespace

JointLimit jointLimitOf(const urdf::Joint& joint) {
  JointLimit limit;
  if (joint.type == urdf::Joint::CONTINUOUS) {
    limit.lower = -std::numeric_limits<double>::infinity();
    limit.upper = std::numeric_limits<double>::infinity();
  }
  if (joint.limits) {
    if (joint.type != urdf::Joint::CONTINUOUS) {
      limit.lower = joint.limits->lower;
      limit.upper = joint.limits->upper;
    }
    limit.max_velocity = joint.limits->velocity;
    limit.max_effort = joint.limits->effort;
  }
  return limit;
}

void addUrdfTree(World::Impl& world, const urdf::ModelInterface& model, const urdf::Link& link,
                 SimTK::MobilizedBody& parent,
                 std::map<std::string, SimTK::MobilizedBodyIndex>& link_mobods) {
  for (const urdf::JointSharedPtr& joint : link.child_joints) {
    urdf::LinkConstSharedPtr child = model.getLink(joint->child_link_name);
    bool moving = isMoving(*joint);
    SimTK::Body::Rigid body(linkMassProperties(*child, moving));
    SimTK::Transform X_PJ = toTransform(joint->parent_to_joint_origin_transform);
    SimTK::UnitVec3 axis(joint->axis.x, joint->axis.y, joint->axis.z);
    SimTK::MobilizedBody mobod;
    if (joint->type == urdf::Joint::PRISMATIC) {
      // Simbody's Slider translates along x: rotate the joint axis onto x on both sides.
      SimTK::Rotation R(axis, SimTK::XAxis);
      mobod = SimTK::MobilizedBody::Slider(parent, X_PJ * SimTK::Transform(R), body,
                                           SimTK::Transform(R));
    } else if (moving) {
      // Pin rotates about z.
      SimTK::Rotation R(axis, SimTK::ZAxis);
      mobod = SimTK::MobilizedBody::Pin(parent, X_PJ * SimTK::Transform(R), body,
                                        SimTK::Transform(R));
    } else {
      mobod = SimTK::MobilizedBody::Weld(parent, X_PJ, body, SimTK::Transform());
    }
    link_mobods[child->name] = mobod.getMobilizedBodyIndex();
    if (moving) {
      JointLimit limit = jointLimitOf(*joint);
      if (std::isfinite(limit.lower) && std::isfinite(limit.upper))
        SimTK::Force::MobilityLinearStop(world.forces, mobod, SimTK::MobilizerQIndex(0),
                                         std::max(limit.max_effort, 1.0) / kStopCompliance,
                                         kStopDissipation, limit.lower, limit.upper);
      if (joint->dynamics && joint->dynamics->damping > 0)
        SimTK::Force::MobilityLinearDamper(world.forces, mobod, SimTK::MobilizerUIndex(0),
                                           joint->dynamics->damping);
    }
    addUrdfTree(world, model, *child, mobod, link_mobods);
  }
}

namespace {

double bottomOf(const model::SceneBody& body) {
  const model::Vec3& p = body.pose.position;
  switch (body.shape.kind) {
    case Shape::Kind::Box: return p[2] - body.shape.size[2] / 2;
    case Shape::Kind::Cylinder: return p[2] - body.shape.size[1] / 2;
    case Shape::Kind::Sphere: return p[2] - body.shape.size[0];
    default: return p[2];
  }
}

bool positiveSize(const Shape& shape) {
  switch (shape.kind) {
    case Shape::Kind::Box: return shape.size[0] > 0 && shape.size[1] > 0 && shape.size[2] > 0;
    case Shape::Kind::Cylinder: return shape.size[0] > 0 && shape.size[1] > 0;
    case Shape::Kind::Sphere: return shape.size[0] > 0;
    case Shape::Kind::Region: return shape.size[0] > 0 && shape.size[1] > 0;
    case Shape::Kind::Urdf: return true;
  }
  return false;
}

ContactSolid solidFor(BodyIndex index, const Shape& shape, SimTK::MobilizedBodyIndex mobod,
                      const SimTK::Transform& X_BS, bool is_static) {
  const model::Vec3& s = shape.size;
  switch (shape.kind) {
    case Shape::Kind::Cylinder: return cylinderSolid(index, mobod, X_BS, s[0], s[1], is_static);
    case Shape::Kind::Sphere: return sphereSolid(index, mobod, X_BS, s[0], is_static);
    default: return boxSolid(index, mobod, X_BS, SimTK::Vec3(s[0], s[1], s[2]) / 2, is_static);
  }
}

}  // namespace

SimTK::Transform scenePose(const model::Pose& pose) {
  return SimTK::Transform(SimTK::Rotation(pose.yaw, SimTK::ZAxis),
                          SimTK::Vec3(pose.position[0], pose.position[1], pose.position[2]));
}

SimTK::Transform graspFrameOnObject(const ObjectInstance& object) {
  return SimTK::Transform(SimTK::Rotation(SimTK::Pi, SimTK::XAxis), object.grasp_point);
}

SimTK::Transform graspFrameOnHand(double yaw) {
  return SimTK::Transform(SimTK::Rotation(yaw, SimTK::ZAxis), SimTK::Vec3(0));
}

bool addRobot(World::Impl& world, BodyIndex index, const model::SceneBody& body,
              std::shared_ptr<const RobotModel> model, DiagnosticSink& diags) {
  RobotInstance robot;
  robot.body = index;
  robot.model = std::move(model);
  const urdf::ModelInterface& urdf = *robot.model->urdf;
  urdf::LinkConstSharedPtr root = urdf.getLink(robot.model->root_link);
  SimTK::Transform X_GB = scenePose(body.pose);
  robot.base = toEigen(X_GB);
  SimTK::MobilizedBody base =
      robot.model->base_joint.empty()
          ? SimTK::MobilizedBody::Weld(world.matter.updGround(), X_GB,
                                       SimTK::Body::Rigid(linkMassProperties(*root, false)),
                                       SimTK::Transform())
          : addMobileBase(world, robot, body, linkMassProperties(*root, true));
  robot.link_mobods[root->name] = base.getMobilizedBodyIndex();
  addUrdfTree(world, urdf, *root, base, robot.link_mobods);

  for (const std::string& name : robot.model->arm_joints) {
    urdf::JointConstSharedPtr joint = urdf.getJoint(name);
    robot.arm_mobods.push_back(robot.link_mobods.at(joint->child_link_name));
    robot.joint_names.push_back(name);
    robot.limits.push_back(jointLimitOf(*joint));
  }
  for (const std::string& name : robot.model->gripper_joints) {
    urdf::JointConstSharedPtr joint = urdf.getJoint(name);
    robot.finger_mobods.push_back(robot.link_mobods.at(joint->child_link_name));
    robot.finger_limits.push_back(jointLimitOf(*joint));
  }
  if (!robot.model->tcp_link.empty()) robot.tcp_mobod = robot.link_mobods.at(robot.model->tcp_link);
  for (const JointLimit& limit : robot.limits)
    if (!(limit.max_effort > 0)) {
      diags.report(DiagnosticKind::SceneNotSimulable, body.span,
                   {world.names[index], "a joint of its URDF has no positive effort limit, so "
                                        "the controller cannot move it"});
      return false;
    }
  world.robot_of_body[index] = world.robots.size();
  world.robots.push_back(std::move(robot));
  return true;
}

bool addObject(World::Impl& world, BodyIndex index, const model::SceneBody& body,
               const std::string& name, DiagnosticSink& diags) {
  const Shape& shape = body.shape;
  std::string problem;
  if (shape.kind == Shape::Kind::Region || shape.kind == Shape::Kind::Urdf)
    problem = "an object must be a box, cylinder or sphere";
  else if (!positiveSize(shape))
    problem = "its shape has a zero or negative size";
  else if (!(body.mass > 0))
    problem = "an object needs a positive mass (write `mass 0.1kg`)";
  if (!problem.empty()) {
    diags.report(DiagnosticKind::SceneNotSimulable, body.span, {name, problem});
    return false;
  }
  const model::Vec3& s = shape.size;
  SimTK::UnitInertia unit =
      shape.kind == Shape::Kind::Box      ? SimTK::UnitInertia::brick(s[0] / 2, s[1] / 2, s[2] / 2)
      : shape.kind == Shape::Kind::Sphere ? SimTK::UnitInertia::sphere(s[0])
                                          : SimTK::UnitInertia::cylinderAlongZ(s[0], s[1] / 2);
  SimTK::Body::Rigid rigid(isBin(shape) ? binMassProperties(shape, body.mass)
                                         : SimTK::MassProperties(body.mass, SimTK::Vec3(0),
                                                                 body.mass * unit));
  SimTK::MobilizedBody::Free mobod(world.matter.updGround(), SimTK::Transform(), rigid,
                                   SimTK::Transform());
  ObjectInstance object;
  object.mobod = mobod.getMobilizedBodyIndex();
  for (const auto& [key, offset] : body.keypoints)
    if (world.keypoint_grasp.valid() && key == world.keypoint_grasp)
      object.grasp_point = SimTK::Vec3(offset[0], offset[1], offset[2]);
  world.objects[index] = object;
  world.addVessel(index, body);
  if (isBin(shape))
    addBinSolids(world.solids, index, object.mobod, SimTK::Transform(), shape, false);
  else
    world.solids.push_back(solidFor(index, shape, object.mobod, SimTK::Transform(), false));
  return true;
}

bool addFixture(World::Impl& world, BodyIndex index, const model::SceneBody& body,
                const std::string& name, DiagnosticSink& diags) {
  const Shape& shape = body.shape;
  if (world.keypoint_button.valid())
    for (const auto& [key, offset] : body.keypoints)
      if (key == world.keypoint_button) world.switches[index] = FixtureState{};
  if (!positiveSize(shape)) {
    diags.report(DiagnosticKind::SceneNotSimulable, body.span,
                 {name, "its shape has a zero or negative size"});
    return false;
  }
  if (shape.kind == Shape::Kind::Region) return true;  // a marked area: no collision
  if (isBin(shape))
    addBinSolids(world.solids, index, SimTK::GroundIndex, scenePose(body.pose), shape, true);
  else
    world.solids.push_back(solidFor(index, shape, SimTK::GroundIndex, scenePose(body.pose), true));
  return true;
}

std::unique_ptr<World> World::build(const model::Domain& domain, const model::Scene& scene,
                                    const RobotModels& robots, DiagnosticSink& diags,
                                    const WorldOptions& options) {
  auto impl = std::make_unique<Impl>();
  Impl& w = *impl;
  w.options = options;
  w.bodies = scene.bodies;
  w.keypoint_grasp = domain.symbols.find("grasp");
  w.keypoint_button = domain.symbols.find("button");
  w.keypoint_mouth = domain.symbols.find("mouth");
  w.robot_of_body.assign(scene.bodies.size(), std::nullopt);
  w.floor_height = 0;
  for (const model::SceneBody& body : scene.bodies) {
    w.names.push_back(domain.nameOf(body.name));
    if (body.role != model::BodyRole::Robot)
      w.floor_height = std::min(w.floor_height, bottomOf(body));
  }
  w.gravity = std::make_unique<SimTK::Force::Gravity>(w.forces, w.matter, -SimTK::ZAxis,
                                                      options.gravity);

  bool ok = true;
  for (BodyIndex i = 0; i < scene.bodies.size(); ++i) {
    const model::SceneBody& body = scene.bodies[i];
    switch (body.role) {
      case model::BodyRole::Robot: {
        auto found = body.shape.kind == Shape::Kind::Urdf ? robots.find(body.shape.urdf_path)
                                                          : robots.end();
        if (found == robots.end() || !found->second) {
          diags.report(DiagnosticKind::SceneNotSimulable, body.span,
                       {w.names[i], body.shape.kind == Shape::Kind::Urdf
                                        ? "its URDF '" + body.shape.urdf_path + "' did not load"
                                        : "a robot must be given as urdf(\"...\")"});
          ok = false;
        } else {
          ok = addRobot(w, i, body, found->second, diags) && ok;
        }
        break;
      }
      case model::BodyRole::Fixture:
        if (body.shape.kind == Shape::Kind::Urdf) {
          auto found = robots.find(body.shape.urdf_path);
          if (found == robots.end() || !found->second) {
            diags.report(DiagnosticKind::SceneNotSimulable, body.span,
                         {w.names[i], "its URDF '" + body.shape.urdf_path + "' did not load"});
            ok = false;
          } else {
            ok = addUrdfFixture(w, i, body, found->second, diags) && ok;
          }
        } else {
          ok = addFixture(w, i, body, w.names[i], diags) && ok;
        }
        break;
      case model::BodyRole::Object: ok = addObject(w, i, body, w.names[i], diags) && ok; break;
    }
  }
  if (!ok) return nullptr;
  w.solids.push_back(floorSolid(w.floor_height));

  ContactParameters contact;
  contact.stiffness = options.contact_stiffness;
  contact.dissipation = options.contact_dissipation;
  contact.friction = options.friction;
  auto* contact_force = new ContactForce(w.solids, w.matter, w.forces, contact);
  SimTK::Force::Custom(w.forces, contact_force);
  w.contact = contact_force;
  SimTK::Force::Custom(w.forces, new ArmControlForce(w));
  SimTK::Force::Custom(w.forces, new GripForce(w));
  addBaseController(w);

  for (std::size_t r = 0; r < w.robots.size(); ++r) {
    if (!w.robots[r].tcp_mobod.isValid()) continue;
    SimTK::MobilizedBody& tcp = w.matter.updMobilizedBody(w.robots[r].tcp_mobod);
    for (const auto& [index, object] : w.objects)
      for (int k = 0; k < kGraspYawVariants; ++k) {
        double yaw = 2 * SimTK::Pi * k / kGraspYawVariants;
        SimTK::Constraint::Weld weld(tcp, graspFrameOnHand(yaw),
                                     w.matter.updMobilizedBody(object.mobod),
                                     graspFrameOnObject(object));
        weld.setDisabledByDefault(true);
        w.welds.push_back(GraspWeld{r, index, yaw, weld.getConstraintIndex()});
      }
  }

  addHandleGrips(w);
  w.system.realizeTopology();
  SimTK::State state = w.system.getDefaultState();
  w.system.realizeModel(state);
  for (RobotInstance& robot : w.robots) {
    for (SimTK::MobilizedBodyIndex b : robot.arm_mobods)
      robot.arm_u.push_back(w.matter.getMobilizedBody(b).getFirstUIndex(state));
    for (SimTK::MobilizedBodyIndex b : robot.finger_mobods)
      robot.finger_u.push_back(w.matter.getMobilizedBody(b).getFirstUIndex(state));
  }
  for (const auto& [index, object] : w.objects)
    w.matter.getMobilizedBody(object.mobod).setQToFitTransform(state, scenePose(w.bodies[index].pose));
  for (RobotInstance& robot : w.robots) {
    // Start at q = 0 moved inside the limits, fingers open, holding that pose.
    Eigen::VectorXd q(robot.arm_mobods.size());
    for (std::size_t i = 0; i < robot.arm_mobods.size(); ++i) {
      q[i] = std::clamp(0.0, robot.limits[i].lower, robot.limits[i].upper);
      w.matter.getMobilizedBody(robot.arm_mobods[i]).setOneQ(state, 0, q[i]);
    }
    double open = 0;
    for (std::size_t i = 0; i < robot.finger_mobods.size(); ++i) {
      w.matter.getMobilizedBody(robot.finger_mobods[i]).setOneQ(state, 0, robot.finger_limits[i].upper);
      open += robot.finger_limits[i].upper;
    }
    robot.control.setpoint = JointSetpoint{q, Eigen::VectorXd::Zero(q.size()), {}};
    robot.control.gripper_command = open;
    robot.control.width_at_last_check = open;
    initMobileBase(w, state, robot);
  }
  w.system.realize(state, SimTK::Stage::Position);
  for (RobotInstance& robot : w.robots) refreshControlGains(w, state, robot);

  w.integrator = std::make_unique<SimTK::SemiExplicitEuler2Integrator>(w.system);
  w.integrator->setAccuracy(options.accuracy);
  // Free flight is exact for the integrator, so unbounded steps would carry a falling box deep
  // into what it lands on before the error control noticed the contact.
  w.integrator->setMaximumStepSize(kMaxStepSize);
  w.integrator->initialize(state);
  return std::unique_ptr<World>(new World(std::move(impl)));
}

}  // namespace btgc::sim
