// Assisted grasping: the geometric test that engages a weld when the gripper closes around an
// object, and the weld bookkeeping (docs/decisions/006-contact-and-grasp.md).
#include <cmath>
#include <limits>

#include "runtime/sim/world_impl.h"

namespace btgc::sim {
namespace {

// The finger gap box in the TCP frame (Panda hand: fingers open along y, pads from 4.5 cm behind
// the TCP to 1.5 cm beyond it, 2 cm deep along x, plus a margin).
constexpr double kGapHalfDepth = 0.02;   // |x|
constexpr double kGapZMin = -0.045, kGapZMax = 0.015;
constexpr double kTouchTolerance = 1e-3;     // fingers within 1 mm of the object's faces
constexpr double kReleaseMargin = 1e-3;      // opening beyond the held width that releases
constexpr double kClosingStep = 1e-4;        // m per check (10 ms) that counts as closing
constexpr double kMaxSnapAngle = 25 * 3.14159265358979323846 / 180;  // refuse a grasp that would twist more

double angleBetween(const SimTK::Rotation& a, const SimTK::Rotation& b) {
  return std::abs((~a * b).convertRotationToAngleAxis()[0]);
}

}  // namespace

double World::Impl::widthBetweenFingers(const SimTK::State& state, std::size_t r,
                                        BodyIndex index) const {
  const RobotInstance& robot = robots[r];
  const SimTK::Transform& X_GT = matter.getMobilizedBody(robot.tcp_mobod).getBodyTransform(state);
  const SimTK::Transform& X_GO = matter.getMobilizedBody(object(index).mobod).getBodyTransform(state);
  SimTK::Rotation R_TO = ~X_GT.R() * X_GO.R();
  SimTK::Vec3 y_in_object = ~R_TO * SimTK::Vec3(0, 1, 0);  // the finger axis, object frame
  const model::Shape& shape = bodies[index].shape;
  const model::Vec3& s = shape.size;
  switch (shape.kind) {
    case model::Shape::Kind::Sphere: return 2 * s[0];
    case model::Shape::Kind::Cylinder: {
      double along_axis = std::abs(y_in_object[2]);
      return 2 * (s[0] * std::sqrt(std::max(0.0, 1 - along_axis * along_axis)) +
                  s[1] / 2 * along_axis);
    }
    default:
      return std::abs(y_in_object[0]) * s[0] + std::abs(y_in_object[1]) * s[1] +
             std::abs(y_in_object[2]) * s[2];
  }
}

bool World::Impl::weldInState(SimTK::State& state, std::size_t r, BodyIndex index,
                              std::optional<double> yaw) {
  RobotInstance& robot = robots[r];
  system.realize(state, SimTK::Stage::Velocity);
  const SimTK::MobilizedBody& tcp = matter.getMobilizedBody(robot.tcp_mobod);
  const SimTK::MobilizedBody& body = matter.getMobilizedBody(object(index).mobod);
  const SimTK::Transform X_GT = tcp.getBodyTransform(state);
  const SimTK::Transform to_object = ~graspFrameOnObject(object(index));

  std::size_t best = welds.size();
  double best_error = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < welds.size(); ++k) {
    const GraspWeld& weld = welds[k];
    if (weld.robot != r || weld.object != index) continue;
    double error;
    if (yaw) {
      error = std::abs(std::remainder(weld.yaw - *yaw, 2 * SimTK::Pi));
    } else {
      SimTK::Transform X_GO = X_GT * graspFrameOnHand(weld.yaw) * to_object;
      error = angleBetween(X_GO.R(), body.getBodyTransform(state).R());
    }
    if (error < best_error) {
      best_error = error;
      best = k;
    }
  }
  if (best == welds.size() || (!yaw && best_error > kMaxSnapAngle)) return false;

  // Move the object exactly onto the weld frame, moving with the hand, then enable the weld.
  SimTK::Transform X_GO = X_GT * graspFrameOnHand(welds[best].yaw) * to_object;
  const SimTK::SpatialVec& V_GT = tcp.getBodyVelocity(state);
  SimTK::Vec3 v = V_GT[1] + V_GT[0] % (X_GO.p() - X_GT.p());
  body.setQToFitTransform(state, X_GO);
  body.setUToFitVelocity(state, SimTK::SpatialVec(V_GT[0], v));
  matter.getConstraint(welds[best].constraint).enable(state);
  system.realize(state, SimTK::Stage::Position);
  robot.control.held = index;
  robot.control.held_weld = best;
  robot.control.held_width = widthBetweenFingers(state, r, index);
  return true;
}

void World::Impl::unweldInState(SimTK::State& state, std::size_t r) {
  RobotControl& control = robots[r].control;
  if (!control.held) return;
  if (control.elastic_grip) control.elastic_grip.reset();
  else matter.getConstraint(welds[control.held_weld].constraint).disable(state);
  control.held.reset();
  control.release_when_taken = false;
}

int World::Impl::holderCount(BodyIndex object) const {
  int count = 0;
  for (const RobotInstance& robot : robots) count += robot.control.held == object;
  return count;
}

void World::Impl::gripElastically(std::size_t r, BodyIndex index, double width) {
  RobotControl& control = robots[r].control;
  const SimTK::State& s = state();
  const SimTK::Transform& X_GT = matter.getMobilizedBody(robots[r].tcp_mobod).getBodyTransform(s);
  const SimTK::Transform& X_GO = matter.getMobilizedBody(object(index).mobod).getBodyTransform(s);
  control.held = index;
  control.elastic_grip = ~X_GT * X_GO;
  control.held_width = width;
}

void World::Impl::followHand(SimTK::State& state, std::size_t r) const {
  const RobotControl& control = robots[r].control;
  if (!control.held) return;
  system.realize(state, SimTK::Stage::Position);
  const ObjectInstance& o = object(*control.held);
  SimTK::Transform X_GT = matter.getMobilizedBody(robots[r].tcp_mobod).getBodyTransform(state);
  const SimTK::MobilizedBody& body = matter.getMobilizedBody(o.mobod);
  if (control.elastic_grip) {
    body.setQToFitTransform(state, X_GT * *control.elastic_grip);
  } else {
    const GraspWeld& weld = welds[control.held_weld];
    body.setQToFitTransform(state, X_GT * graspFrameOnHand(weld.yaw) * ~graspFrameOnObject(o));
  }
  body.setUToFitVelocity(state, SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
}

void World::Impl::updateGrasps() {
  for (std::size_t r = 0; r < robots.size(); ++r) {
    RobotInstance& robot = robots[r];
    if (!robot.tcp_mobod.isValid() || robot.finger_mobods.empty()) continue;
    RobotControl& control = robot.control;
    if (control.held_handle) {
      if (control.gripper_command > control.held_width + kReleaseMargin) {
        SimTK::State s = state();
        releaseHandle(s, r);
        reinitialize(s);
      }
      continue;
    }
    if (control.held) {
      if (control.gripper_command > control.held_width + kReleaseMargin) {
        SimTK::State s = state();
        unweldInState(s, r);
        reinitialize(s);
      }
      continue;
    }
    const SimTK::State& s = state();
    double width = 0;
    for (SimTK::MobilizedBodyIndex finger : robot.finger_mobods)
      width += matter.getMobilizedBody(finger).getOneQ(s, 0);
    // An object is grasped when the closing fingers reach its faces: their opening was at least
    // its width at the previous check and is at most its width now.
    const double before = control.width_at_last_check;
    control.width_at_last_check = width;
    // Not closing: fingers held still jitter by micrometres, which must not count (a hand that
    // has just handed an object over would grip it again).
    if (width >= before - kClosingStep) continue;
    const SimTK::Transform& X_GT = matter.getMobilizedBody(robot.tcp_mobod).getBodyTransform(s);
    for (const auto& [index, o] : objects) {
      const bool taken = holderCount(index) > 0;
      const SimTK::Transform& X_GO = matter.getMobilizedBody(o.mobod).getBodyTransform(s);
      SimTK::Vec3 c = ~X_GT * X_GO.p();
      const bool centred = std::abs(c[0]) <= kGapHalfDepth && c[2] >= kGapZMin &&
                           c[2] <= kGapZMax && std::abs(c[1]) <= before / 2;
      // Away from its centre the hand may still close on a box: the TCP inside it (the end of a
      // long crate, the free end of a bar that another hand holds).
      const SimTK::Vec3 tcp_in_object = ~X_GO * X_GT.p();
      const model::Vec3& size = bodies[index].shape.size;
      const bool within = bodies[index].shape.kind == model::Shape::Kind::Box &&
                          std::abs(tcp_in_object[0]) <= size[0] / 2 &&
                          std::abs(tcp_in_object[1]) <= size[1] / 2 &&
                          std::abs(tcp_in_object[2]) <= size[2] / 2 + kTouchTolerance;
      if (!centred && !within) continue;
      double object_width = widthBetweenFingers(s, r, index);
      if (object_width > before + kTouchTolerance || width > object_width + kTouchTolerance)
        continue;
      if (centred && !taken) {
        SimTK::State copy = s;
        if (weldInState(copy, r, index, std::nullopt)) {
          reinitialize(copy);
          break;
        }
        continue;  // refused: it would twist too far
      }
      // Held already, or gripped off-centre: held where it is in the hand, elastically. A hand
      // that is handing the object over lets go in the same instant.
      gripElastically(r, index, object_width);
      for (std::size_t other = 0; other < robots.size(); ++other)
        if (other != r && robots[other].control.held == index &&
            robots[other].control.release_when_taken) {
          // Its fingers stay where they were (they do not close on through the object and
          // grip it again) until it is told to open.
          RobotControl& giver = robots[other].control;
          giver.gripper_command = giver.held_width;
          giver.width_at_last_check = 0;
          SimTK::State copy = state();
          unweldInState(copy, other);
          reinitialize(copy);
        }
      break;
    }
    if (!control.held) gripHandle(r, before, width);
  }
}

}  // namespace btgc::sim
