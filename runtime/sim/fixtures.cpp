// Articulated fixtures built from URDF (cabinets, drawers, appliances), handle grips, and the
// press rule of switches (docs/worlds.md, docs/decisions/011-articulated-fixtures.md).
#include <cmath>
#include <limits>

#include <urdf_model/model.h>

#include "runtime/sim/contact_force.h"
#include "runtime/sim/world_impl.h"

namespace btgc::sim {
namespace {

// A handle is caught like an object: its origin in the finger gap box of the closing hand
// (TCP frame, as grasp.cpp's), and the fingers stop on a bar this wide.
constexpr double kHandleWidth = 0.02;         // m
constexpr double kGapHalfDepth = 0.02;        // |x|
constexpr double kGapZMin = -0.045, kGapZMax = 0.015;
constexpr double kReleaseMargin = 1e-3;

bool movesRelativeToRoot(const urdf::ModelInterface& model, const urdf::Link& link) {
  for (urdf::LinkConstSharedPtr l = model.getLink(link.name); l && l->parent_joint;
       l = model.getLink(l->parent_joint->parent_link_name))
    if (l->parent_joint->type != urdf::Joint::FIXED) return true;
  return false;
}

// The first moving joint in a depth-first walk from the root (the fixture's articulation).
const urdf::Joint* firstMovingJoint(const urdf::ModelInterface& model, const urdf::Link& link) {
  for (const urdf::JointSharedPtr& joint : link.child_joints) {
    if (joint->type != urdf::Joint::FIXED) return joint.get();
    if (const urdf::Joint* below = firstMovingJoint(model, *model.getLink(joint->child_link_name)))
      return below;
  }
  return nullptr;
}

SimTK::Transform toTransform(const urdf::Pose& pose) {
  SimTK::Quaternion q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  return SimTK::Transform(SimTK::Rotation(q),
                          SimTK::Vec3(pose.position.x, pose.position.y, pose.position.z));
}

}  // namespace

bool addUrdfFixture(World::Impl& world, BodyIndex index, const model::SceneBody& body,
                    std::shared_ptr<const RobotModel> model, DiagnosticSink& diags) {
  const urdf::ModelInterface& urdf = *model->urdf;
  urdf::LinkConstSharedPtr root = urdf.getLink(model->root_link);
  FixtureInstance fixture;
  SimTK::MobilizedBody::Weld base(world.matter.updGround(), scenePose(body.pose),
                                  SimTK::Body::Rigid(SimTK::MassProperties(0, SimTK::Vec3(0),
                                                                           SimTK::Inertia(0))),
                                  SimTK::Transform());
  fixture.link_mobods[root->name] = base.getMobilizedBodyIndex();
  addUrdfTree(world, urdf, *root, base, fixture.link_mobods);

  for (const auto& [name, link] : urdf.links_) {
    bool moving = movesRelativeToRoot(urdf, *link);
    for (const urdf::CollisionSharedPtr& collision : link->collision_array) {
      if (!collision->geometry || collision->geometry->type != urdf::Geometry::BOX) continue;
      const auto& box = static_cast<const urdf::Box&>(*collision->geometry);
      SimTK::Vec3 half(box.dim.x / 2, box.dim.y / 2, box.dim.z / 2);
      if (!(half[0] > 0 && half[1] > 0 && half[2] > 0)) continue;
      world.solids.push_back(boxSolid(index, fixture.link_mobods.at(name),
                                      toTransform(collision->origin), half, !moving));
    }
  }
  if (const urdf::Joint* joint = firstMovingJoint(urdf, *root)) {
    fixture.articulation = fixture.link_mobods.at(joint->child_link_name);
    fixture.articulation_limit = jointLimitOf(*joint);
    fixture.articulation_revolute = joint->type != urdf::Joint::PRISMATIC;
    fixture.articulation_joint = joint->name;
  }
  if (urdf::LinkConstSharedPtr inside = urdf.getLink("inside")) {
    if (inside->visual && inside->visual->geometry &&
        inside->visual->geometry->type == urdf::Geometry::BOX) {
      const auto& box = static_cast<const urdf::Box&>(*inside->visual->geometry);
      fixture.interior = std::make_pair(std::string("inside"),
                                        SimTK::Vec3(box.dim.x / 2, box.dim.y / 2, box.dim.z / 2));
    } else {
      diags.report(DiagnosticKind::SceneNotSimulable, body.span,
                   {world.names[index], "its URDF link 'inside' needs a <visual> box (the "
                                        "interior volume)"});
      return false;
    }
  }
  if (fixture.link_mobods.count("button")) world.switches[index] = FixtureState{};
  world.fixtures[index] = std::move(fixture);
  return true;
}

void addHandleGrips(World::Impl& world) {
  for (std::size_t r = 0; r < world.robots.size(); ++r) {
    if (!world.robots[r].tcp_mobod.isValid()) continue;
    for (const auto& [index, fixture] : world.fixtures) {
      auto handle = fixture.link_mobods.find("handle");
      if (handle == fixture.link_mobods.end()) continue;
      SimTK::Constraint::Ball ball(world.matter.updMobilizedBody(world.robots[r].tcp_mobod),
                                   SimTK::Vec3(0), world.matter.updMobilizedBody(handle->second),
                                   SimTK::Vec3(0));
      ball.setDisabledByDefault(true);
      world.handle_grips.push_back(HandleGrip{r, index, handle->second, ball.getConstraintIndex()});
    }
  }
}

std::optional<SimTK::Transform> World::Impl::linkTransform(const SimTK::State& state,
                                                           BodyIndex fixture,
                                                           const std::string& link) const {
  auto found = fixtures.find(fixture);
  if (found == fixtures.end()) return std::nullopt;
  auto mobod = found->second.link_mobods.find(link);
  if (mobod == found->second.link_mobods.end()) return std::nullopt;
  return matter.getMobilizedBody(mobod->second).getBodyTransform(state);
}

std::optional<SimTK::Vec3> World::Impl::buttonPoint(const SimTK::State& state,
                                                    BodyIndex fixture) const {
  if (auto X = linkTransform(state, fixture, "button")) return X->p();
  const model::SceneBody& body = bodies.at(fixture);
  for (const auto& [key, offset] : body.keypoints)
    if (keypoint_button.valid() && key == keypoint_button)
      return scenePose(body.pose) * SimTK::Vec3(offset[0], offset[1], offset[2]);
  return std::nullopt;
}

bool World::Impl::gripHandle(std::size_t r, double width_before, double width_now) {
  RobotInstance& robot = robots[r];
  if (width_before < kHandleWidth || width_now > kHandleWidth + kReleaseMargin) return false;
  const SimTK::State& s = state();
  const SimTK::Transform& X_GT = matter.getMobilizedBody(robot.tcp_mobod).getBodyTransform(s);
  for (std::size_t g = 0; g < handle_grips.size(); ++g) {
    const HandleGrip& grip = handle_grips[g];
    if (grip.robot != r) continue;
    bool taken = false;
    for (const RobotInstance& other : robots) taken = taken || other.control.held_handle == g;
    if (taken) continue;
    SimTK::Vec3 c = ~X_GT * matter.getMobilizedBody(grip.handle_mobod).getBodyOriginLocation(s);
    if (std::abs(c[0]) > kGapHalfDepth || c[2] < kGapZMin || c[2] > kGapZMax ||
        std::abs(c[1]) > width_before / 2)
      continue;
    // Enabling the ball lets the initial projection close the small gap (it moves the arm and
    // the door a little); the hand keeps its orientation, the handle turns in it.
    SimTK::State copy = s;
    matter.getConstraint(grip.constraint).enable(copy);
    robot.control.held_handle = g;
    robot.control.held_width = kHandleWidth;
    reinitialize(copy);
    return true;
  }
  return false;
}

void World::Impl::releaseHandle(SimTK::State& state, std::size_t r) {
  RobotControl& control = robots[r].control;
  if (!control.held_handle) return;
  matter.getConstraint(handle_grips[*control.held_handle].constraint).disable(state);
  control.held_handle.reset();
}

void World::Impl::updateSwitches() {
  if (switches.empty()) return;
  const SimTK::State& s = state();
  for (auto& [index, sw] : switches) {
    std::optional<SimTK::Vec3> button = buttonPoint(s, index);
    if (!button) continue;
    bool in_zone = false;
    for (const RobotInstance& robot : robots) {
      if (!robot.tcp_mobod.isValid()) continue;
      const SimTK::MobilizedBody& hand = matter.getMobilizedBody(robot.tcp_mobod);
      in_zone = in_zone || ((hand.getBodyOriginLocation(s) - *button).norm() <= kPressRadius &&
                            hand.getBodyOriginVelocity(s).norm() <= kPressSpeed);
    }
    if (in_zone && !sw.pressed) sw.switched_on = !sw.switched_on;
    sw.pressed = in_zone;
  }
}

void World::Impl::updateHeat(double dt) {
  if (switches.empty() || !(dt > 0)) return;
  const SimTK::State& s = state();
  for (const auto& [index, sw] : switches) {
    if (!sw.switched_on) continue;
    auto fixture = fixtures.find(index);
    if (fixture == fixtures.end() || !fixture->second.interior) continue;
    std::optional<SimTK::Transform> X = linkTransform(s, index, fixture->second.interior->first);
    if (!X) continue;
    const SimTK::Vec3& half = fixture->second.interior->second;
    for (const auto& [object_index, object] : objects) {
      const SimTK::Vec3 p =
          ~*X * matter.getMobilizedBody(object.mobod).getBodyOriginLocation(s);
      if (std::abs(p[0]) <= half[0] && std::abs(p[1]) <= half[1] && std::abs(p[2]) <= half[2])
        heat[object_index] += dt;
    }
  }
}

}  // namespace btgc::sim
