#include "runtime/arm/collision_watch.h"

#include <urdf_model/model.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

#include "runtime/arm/urdf_pose.h"

namespace btgc::arm {
namespace {

using Placed = CollisionWatch::Placed;

// Signed distance from a point to a box: negative inside (minus the depth to the nearest face).
double boxDistance(const Eigen::Vector3d& p, const Placed& box) {
  const Eigen::Vector3d local = box.pose.linear().transpose() * (p - box.pose.translation());
  const Eigen::Vector3d q = local.cwiseAbs() - box.half;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

// The minimum over the segment a–b of a convex function of the point (golden-section search).
double minimumAlong(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                    const std::function<double(const Eigen::Vector3d&)>& f) {
  if ((b - a).squaredNorm() < 1e-12) return f(a);
  const double g = (std::sqrt(5.0) - 1) / 2;
  double lo = 0, hi = 1;
  double t1 = hi - g * (hi - lo), t2 = lo + g * (hi - lo);
  double f1 = f(a + t1 * (b - a)), f2 = f(a + t2 * (b - a));
  for (int i = 0; i < 24; ++i) {  // 0.618^24: 1e-5 of the segment
    if (f1 < f2) {
      hi = t2, t2 = t1, f2 = f1;
      t1 = hi - g * (hi - lo);
      f1 = f(a + t1 * (b - a));
    } else {
      lo = t1, t1 = t2, f1 = f2;
      t2 = lo + g * (hi - lo);
      f2 = f(a + t2 * (b - a));
    }
  }
  return std::min({f1, f2, f(a), f(b)});
}

double segmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 < 1e-12 ? 0.0 : std::clamp((p - a).dot(ab) / length2, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

// Penetration depth of two boxes by the separating-axis test: the smallest overlap of their
// projections over the 15 candidate axes (negative: separated by at least that much).
double boxBoxDepth(const Placed& x, const Placed& y) {
  const Eigen::Matrix3d& A = x.pose.linear();
  const Eigen::Matrix3d& B = y.pose.linear();
  const Eigen::Vector3d d = y.pose.translation() - x.pose.translation();
  double depth = std::numeric_limits<double>::infinity();
  auto test = [&](const Eigen::Vector3d& axis) {
    const double n = axis.norm();
    if (n < 1e-9) return;  // parallel edges: covered by the face axes
    const Eigen::Vector3d l = axis / n;
    const double rx = (A.transpose() * l).cwiseAbs().dot(x.half);
    const double ry = (B.transpose() * l).cwiseAbs().dot(y.half);
    depth = std::min(depth, rx + ry - std::abs(d.dot(l)));
  };
  for (int i = 0; i < 3; ++i) test(A.col(i));
  for (int i = 0; i < 3; ++i) test(B.col(i));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) test(A.col(i).cross(B.col(j)));
  return depth;
}

// How deep two shapes overlap (m; negative or zero: apart).
double penetration(const Placed& x, const Placed& y) {
  if (x.box && y.box) return boxBoxDepth(x, y);
  if (x.box != y.box) {
    const Placed& box = x.box ? x : y;
    const Placed& capsule = x.box ? y : x;
    return capsule.radius - minimumAlong(capsule.a, capsule.b, [&](const Eigen::Vector3d& p) {
             return boxDistance(p, box);
           });
  }
  return x.radius + y.radius - minimumAlong(x.a, x.b, [&](const Eigen::Vector3d& p) {
           return segmentDistance(p, y.a, y.b);
         });
}

Placed placeSolid(const sim::World::Solid& solid) {
  Placed p;
  p.centre = solid.pose.translation();
  if (solid.sphere) {
    p.box = false;
    p.a = p.b = p.centre;
    p.radius = p.bound = solid.half_extents.x();
  } else {
    p.pose = solid.pose;
    p.half = solid.half_extents;
    p.bound = solid.half_extents.norm();
  }
  return p;
}

bool near(const Placed& x, const Placed& y, double margin) {
  const double reach = x.bound + y.bound + margin;
  return (x.centre - y.centre).squaredNorm() <= reach * reach;
}

// Signed distance from a point to a solid.
double solidDistance(const Eigen::Vector3d& p, const Placed& solid) {
  return solid.box ? boxDistance(p, solid) : (p - solid.a).norm() - solid.radius;
}

}  // namespace

std::string Collision::describe(const sim::World& world) const {
  char depth_text[40];
  std::snprintf(depth_text, sizeof depth_text, " (%.0f mm deep)", depth * 1e3);
  return std::string("collision: the ") + (hand ? "hand" : "arm (link '" + link + "')") +
         " hit '" + world.name(body) + "'" + depth_text;
}

CollisionWatch::CollisionWatch(const sim::World& world, sim::BodyIndex robot,
                               const std::optional<Eigen::Vector3d>& target,
                               const CollisionTolerances& tolerances)
    : robot_(robot), tolerances_(tolerances) {
  const sim::RobotModel& model = world.robotModel(robot);
  const urdf::ModelInterface& urdf = *model.urdf;
  // The hand: the link the TCP hangs off, and everything below it (the fingers).
  std::string hand_link;
  if (!model.tcp_link.empty())
    if (urdf::LinkConstSharedPtr tcp = urdf.getLink(model.tcp_link); tcp && tcp->parent_joint)
      hand_link = tcp->parent_joint->parent_link_name;

  struct Pending {
    urdf::LinkConstSharedPtr link;
    int frame;
    bool moving, hand;
  };
  std::vector<Pending> stack{{urdf.getLink(model.root_link), -1, false, false}};
  while (!stack.empty()) {
    const Pending at = stack.back();
    stack.pop_back();
    if (!at.link) continue;
    const bool hand = at.hand || at.link->name == hand_link;
    if (at.moving)
      for (const urdf::CollisionSharedPtr& collision : at.link->collision_array) {
        if (!collision || !collision->geometry) continue;
        Part part;
        part.frame = at.frame;
        part.link = at.link->name;
        part.hand = hand;
        part.palm = at.link->name == hand_link;
        part.origin = toIsometry(collision->origin);
        switch (collision->geometry->type) {
          case urdf::Geometry::BOX: {
            const auto& box = static_cast<const urdf::Box&>(*collision->geometry);
            part.half = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z) / 2;
            break;
          }
          case urdf::Geometry::CYLINDER: {
            // A capsule around the cylinder's axis: the links' cylinders already round them up.
            const auto& cylinder = static_cast<const urdf::Cylinder&>(*collision->geometry);
            part.box = false;
            part.radius = cylinder.radius;
            part.half_length = cylinder.length / 2;
            break;
          }
          case urdf::Geometry::SPHERE:
            part.box = false;
            part.radius = static_cast<const urdf::Sphere&>(*collision->geometry).radius;
            break;
          default: continue;  // meshes are not watched
        }
        parts_.push_back(part);
      }
    for (const urdf::JointSharedPtr& joint : at.link->child_joints) {
      Frame frame;
      frame.parent = at.frame;
      frame.origin = toIsometry(joint->parent_to_joint_origin_transform);
      frame.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z);
      if (frame.axis.norm() > 1e-12) frame.axis.normalize();
      bool moving = true;
      switch (joint->type) {
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS: frame.motion = Frame::Motion::Revolute; break;
        case urdf::Joint::PRISMATIC: frame.motion = Frame::Motion::Prismatic; break;
        default: moving = false; break;
      }
      const auto arm = std::find(model.arm_joints.begin(), model.arm_joints.end(), joint->name);
      if (arm != model.arm_joints.end())
        frame.arm_joint = static_cast<int>(arm - model.arm_joints.begin());
      frame.finger = std::find(model.gripper_joints.begin(), model.gripper_joints.end(),
                               joint->name) != model.gripper_joints.end();
      frames_.push_back(frame);
      stack.push_back({urdf.getLink(joint->child_link_name), static_cast<int>(frames_.size()) - 1,
                       at.moving || moving, hand});
    }
  }

  // What this motion may touch: the body nearest its target, and how deep the robot already is
  // in each solid (it may move out of those, not further in).
  const std::vector<Placed> placed = placeParts(world);
  const std::vector<sim::World::Solid> solids = world.solids();
  const std::optional<sim::BodyIndex> held = world.heldObject(robot);
  ignored_.assign(solids.size(), 0);
  start_depth_.assign(solids.size(), 0.0);
  std::optional<sim::BodyIndex> sent_to;
  double nearest = tolerances_.target_margin;
  for (std::size_t i = 0; i < solids.size(); ++i) {
    const Placed solid = placeSolid(solids[i]);
    if (target && solids[i].body != held) {
      const double distance = solidDistance(*target, solid);
      if (distance < nearest) nearest = distance, sent_to = solids[i].body;
    }
    for (const Placed& part : placed)
      if (near(part, solid, 0)) start_depth_[i] = std::max(start_depth_[i], penetration(part, solid));
  }
  // The grip segment: along the approach axis between the fingers, over the fingers' length.
  // What it passes through when the motion starts is between the fingers (just let go of, or
  // about to be grasped).
  std::optional<sim::BodyIndex> between;
  if (!model.tcp_link.empty()) {
    const Eigen::Isometry3d tcp = world.tcpPose(robot);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t k = 0; k < parts_.size(); ++k) {
      if (!parts_[k].hand || parts_[k].palm || !placed[k].box) continue;
      const Eigen::Vector3d c = tcp.inverse() * placed[k].centre;
      const double reach = placed[k].half.norm();
      lo = std::min(lo, c.z() - reach), hi = std::max(hi, c.z() + reach);
    }
    if (lo < hi) {
      const Eigen::Vector3d a = tcp * Eigen::Vector3d(0, 0, lo), b = tcp * Eigen::Vector3d(0, 0, hi);
      double inside = 0;
      for (std::size_t i = 0; i < solids.size(); ++i) {
        if (solids[i].body == held || world.role(solids[i].body) != model::BodyRole::Object) continue;
        const Placed solid = placeSolid(solids[i]);
        const double d = minimumAlong(a, b, [&](const Eigen::Vector3d& p) {
          return solidDistance(p, solid);
        });
        if (d < inside) inside = d, between = solids[i].body;
      }
    }
  }
  for (std::size_t i = 0; i < solids.size(); ++i)
    ignored_[i] = (sent_to && solids[i].body == *sent_to) ||
                  (between && solids[i].body == *between) ||
                  (!tolerances_.fixtures && world.role(solids[i].body) == model::BodyRole::Fixture);
}

std::vector<CollisionWatch::Placed> CollisionWatch::placeParts(const sim::World& world) const {
  const Eigen::VectorXd q = world.q(robot_);
  const double finger = world.gripperMaxWidth(robot_) > 0 ? world.gripperWidth(robot_) / 2 : 0;
  std::vector<Eigen::Isometry3d> poses(frames_.size());
  const Eigen::Isometry3d base = world.basePose(robot_);
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    const Frame& f = frames_[i];
    const double value = f.arm_joint >= 0 && f.arm_joint < q.size() ? q[f.arm_joint]
                         : f.finger                                ? finger
                                                                   : 0.0;
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (f.motion == Frame::Motion::Revolute)
      motion.linear() = Eigen::AngleAxisd(value, f.axis).toRotationMatrix();
    else if (f.motion == Frame::Motion::Prismatic)
      motion.translation() = value * f.axis;
    poses[i] = (f.parent < 0 ? base : poses[f.parent]) * f.origin * motion;
  }
  std::vector<Placed> out;
  out.reserve(parts_.size());
  for (const Part& part : parts_) {
    const Eigen::Isometry3d pose = (part.frame < 0 ? base : poses[part.frame]) * part.origin;
    Placed p;
    p.box = part.box;
    p.centre = pose.translation();
    if (part.box) {
      p.pose = pose;
      p.half = part.half;
      p.bound = part.half.norm();
    } else {
      const Eigen::Vector3d axis = pose.linear().col(2) * part.half_length;
      p.a = p.centre - axis;
      p.b = p.centre + axis;
      p.radius = part.radius;
      p.bound = part.half_length + part.radius;
    }
    out.push_back(p);
  }
  return out;
}

std::vector<Collision> CollisionWatch::collide(const sim::World& world, bool everything) const {
  const std::vector<Placed> placed = placeParts(world);
  const std::vector<sim::World::Solid> solids = world.solids();
  const std::optional<sim::BodyIndex> held = world.heldObject(robot_);
  const std::optional<sim::BodyIndex> handle = world.heldHandle(robot_);
  std::vector<Placed> scene;
  scene.reserve(solids.size());
  for (const sim::World::Solid& solid : solids) scene.push_back(placeSolid(solid));

  // Supports: solids within support_gap of the held object.
  std::vector<char> support(solids.size(), 0);
  if (held && !everything)
    for (std::size_t h = 0; h < solids.size(); ++h) {
      if (solids[h].body != *held) continue;
      for (std::size_t i = 0; i < solids.size(); ++i)
        if (solids[i].body != *held && near(scene[h], scene[i], tolerances_.support_gap) &&
            penetration(scene[h], scene[i]) > -tolerances_.support_gap)
          support[i] = 1;
    }

  std::vector<Collision> out;
  for (std::size_t i = 0; i < solids.size(); ++i) {
    double allowed = 0;
    if (!everything) {
      if ((i < ignored_.size() && ignored_[i]) || solids[i].body == held ||
          solids[i].body == handle)
        continue;
      allowed = (support[i] ? tolerances_.support_tolerance : tolerances_.penetration) +
                (i < start_depth_.size() ? start_depth_[i] : 0.0);
    }
    for (std::size_t k = 0; k < placed.size(); ++k) {
      const Part& part = parts_[k];
      if (!everything && !part.hand && !tolerances_.arm_links) continue;
      if (!near(placed[k], scene[i], 0)) continue;
      const double depth = penetration(placed[k], scene[i]);
      const double part_allowed =
          part.palm ? std::max(allowed, allowed - tolerances_.penetration +
                                            tolerances_.palm_penetration)
                    : allowed;
      if ((!everything && depth > part_allowed) || (everything && depth > 0))
        out.push_back(Collision{solids[i].body, part.link, part.hand, depth});
    }
  }
  return out;
}

std::optional<Collision> CollisionWatch::check(const sim::World& world) const {
  std::optional<Collision> deepest;
  for (Collision& c : collide(world, false))
    if (!deepest || c.depth > deepest->depth) deepest = std::move(c);
  return deepest;
}

std::vector<Collision> CollisionWatch::overlaps(const sim::World& world) const {
  return collide(world, true);
}

}  // namespace btgc::arm
