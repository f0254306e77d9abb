#include "runtime/arm/keypoints.h"

#include <cmath>

namespace btgc::arm {

double verticalHalfExtent(const model::Shape& shape, const Eigen::Matrix3d& rotation) {
  using Kind = model::Shape::Kind;
  // The world z axis seen in the body frame: how much each body axis points up.
  const Eigen::Vector3d up = rotation.row(2).transpose().cwiseAbs();
  switch (shape.kind) {
    case Kind::Box:
      return 0.5 * (up.x() * shape.size[0] + up.y() * shape.size[1] + up.z() * shape.size[2]);
    case Kind::Cylinder: {  // radius, height; axis = body z
      const double sin_tilt = std::sqrt(std::max(0.0, 1 - up.z() * up.z()));
      return up.z() * 0.5 * shape.size[1] + sin_tilt * shape.size[0];
    }
    case Kind::Sphere: return shape.size[0];
    case Kind::Region:
    case Kind::Urdf: return 0;
  }
  return 0;
}

std::optional<Eigen::Vector3d> keypoint(const EvaluationContext& context, sim::BodyIndex body,
                                        std::string_view name, std::string* error) {
  const sim::World& world = context.world;
  if (body >= world.bodyCount()) {
    *error = "no body with index " + std::to_string(body) + " in the world";
    return std::nullopt;
  }
  const Eigen::Isometry3d pose = world.pose(body);
  if (body < context.scene.bodies.size()) {
    for (const auto& [symbol, offset] : context.scene.bodies[body].keypoints) {
      if (context.domain.nameOf(symbol) == name)
        return pose * Eigen::Vector3d(offset[0], offset[1], offset[2]);
    }
  }
  // A URDF fixture's links are its keypoints (a handle moves with its door).
  if (auto link = world.linkPose(body, name)) return link->translation();
  const Eigen::Vector3d centre = pose.translation();
  if (name == "center") return centre;
  if (name == "top" || name == "bottom") {
    const double h = verticalHalfExtent(world.shape(body), pose.linear());
    return centre + Eigen::Vector3d(0, 0, name == "top" ? h : -h);
  }
  if (name == "grasp") {
    if (world.role(body) == model::BodyRole::Object) return pose * world.graspPoint(body);
    return centre;
  }
  *error = "'" + world.name(body) + "' has no keypoint '" + std::string(name) + "'";
  return std::nullopt;
}

Eigen::Vector3d above(const Eigen::Vector3d& p, double distance) {
  return p + Eigen::Vector3d(0, 0, distance);
}

std::optional<Eigen::Vector3d> placePoint(const EvaluationContext& context, sim::BodyIndex held,
                                          sim::BodyIndex surface, std::string* error) {
  const auto top = keypoint(context, surface, "top", error);
  const auto grasp = keypoint(context, held, "grasp", error);
  const auto bottom = keypoint(context, held, "bottom", error);
  if (!top || !grasp || !bottom) return std::nullopt;
  return above(*top, grasp->z() - bottom->z());
}

}  // namespace btgc::arm

namespace btgc::arm {

std::optional<Eigen::Vector3d> insidePoint(const EvaluationContext& context, sim::BodyIndex held,
                                           sim::BodyIndex container, std::string* error) {
  const auto interior = context.world.interior(container);
  if (!interior) return placePoint(context, held, container, error);
  const auto grasp = keypoint(context, held, "grasp", error);
  const auto bottom = keypoint(context, held, "bottom", error);
  if (!grasp || !bottom) return std::nullopt;
  const Eigen::Vector3d floor =
      interior->pose * Eigen::Vector3d(0, 0, -interior->half_extents.z());
  return above(floor, grasp->z() - bottom->z());
}

Eigen::Vector3d outOf(const EvaluationContext& context, sim::BodyIndex container,
                      const Eigen::Vector3d& p, double distance) {
  const auto interior = context.world.interior(container);
  const auto opening = context.world.linkPose(container, "opening");
  if (!interior || !opening) return above(p, distance);
  const Eigen::Vector3d out = opening->translation() - interior->pose.translation();
  return p + distance * out.normalized();
}

}  // namespace btgc::arm
