#include "runtime/sense/geometry.h"

#include <algorithm>
#include <cmath>

namespace btgc::sense {

Eigen::Vector3d halfExtents(const model::Shape& shape) {
  using Kind = model::Shape::Kind;
  const model::Vec3& s = shape.size;
  switch (shape.kind) {
    case Kind::Box:
      return {s[0] / 2, s[1] / 2, s[2] / 2};
    case Kind::Cylinder:
      return {s[0], s[0], s[1] / 2};
    case Kind::Sphere:
      return {s[0], s[0], s[0]};
    case Kind::Region:
      return {s[0] / 2, s[1] / 2, 0};
    case Kind::Urdf:
      return Eigen::Vector3d::Zero();
  }
  return Eigen::Vector3d::Zero();
}

Eigen::Vector3d worldHalfExtents(const sim::World& world, sim::BodyIndex body) {
  const Eigen::Matrix3d r = world.pose(body).linear();
  return r.cwiseAbs() * halfExtents(world.shape(body));
}

double bottomOf(const sim::World& world, sim::BodyIndex body) {
  return world.pose(body).translation().z() - worldHalfExtents(world, body).z();
}

double topOf(const sim::World& world, sim::BodyIndex body) {
  return world.pose(body).translation().z() + worldHalfExtents(world, body).z();
}

bool overFootprint(const sim::World& world, sim::BodyIndex s, const Eigen::Vector3d& p,
                   double margin) {
  const Eigen::Isometry3d pose = world.pose(s);
  const Eigen::Vector3d local = pose.inverse() * p;
  const Eigen::Vector3d h = halfExtents(world.shape(s));
  switch (world.shape(s).kind) {
    case model::Shape::Kind::Cylinder:
      return std::hypot(local.x(), local.y()) <= h.x() + margin;
    case model::Shape::Kind::Sphere:
      // Only the flattish cap of a sphere can carry anything.
      return std::hypot(local.x(), local.y()) <= 0.3 * h.x() + margin;
    default:
      return std::abs(local.x()) <= h.x() + margin && std::abs(local.y()) <= h.y() + margin;
  }
}

bool overlapsFootprint(const sim::World& world, sim::BodyIndex x, sim::BodyIndex s, double inset) {
  // x's extent expressed in s's frame (about its z axis only: supports are upright).
  const Eigen::Isometry3d s_pose = world.pose(s);
  const Eigen::Matrix3d r_sx = s_pose.linear().transpose() * world.pose(x).linear();
  const Eigen::Vector3d hx = r_sx.cwiseAbs() * halfExtents(world.shape(x));
  const Eigen::Vector3d c = s_pose.inverse() * world.pose(x).translation();
  const Eigen::Vector3d hs = halfExtents(world.shape(s));
  return std::abs(c.x()) < hs.x() + hx.x() - inset && std::abs(c.y()) < hs.y() + hx.y() - inset;
}

double horizontalDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::hypot(a.x() - b.x(), a.y() - b.y());
}

}  // namespace btgc::sense
