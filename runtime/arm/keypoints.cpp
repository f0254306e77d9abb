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

namespace {

constexpr double kSpotClearance = 0.01;  // m between the placed object's outline and another's
constexpr double kRingStep = 0.02;       // m between the rings of candidate spots
constexpr int kSpotsPerRing = 16;

// The radius of the body's outline seen from above (a box's half diagonal).
double outlineRadius(const model::Shape& shape) {
  switch (shape.kind) {
    case model::Shape::Kind::Box: return 0.5 * std::hypot(shape.size[0], shape.size[1]);
    case model::Shape::Kind::Cylinder:
    case model::Shape::Kind::Sphere: return shape.size[0];
    default: return 0;
  }
}

// Whether the held object, its centre at `p` on the table `surface`, stays on the table's top
// and clear of every other object standing in the height it will take up there, and of the
// table's button.
bool spotIsFree(const sim::World& world, sim::BodyIndex held, sim::BodyIndex surface,
                const Eigen::Vector3d& p, double top, double height) {
  const model::Shape& table = world.shape(surface);
  const double r = outlineRadius(world.shape(held));
  const Eigen::Vector3d local = world.pose(surface).inverse() * p;
  if (std::abs(local.x()) > table.size[0] / 2 - r || std::abs(local.y()) > table.size[1] / 2 - r)
    return false;
  if (!world.keepsButtonFree(surface, p, r)) return false;
  for (sim::BodyIndex y : world.bodies(model::BodyRole::Object)) {
    if (y == held || world.holder(y)) continue;
    const Eigen::Isometry3d pose = world.pose(y);
    const double h = verticalHalfExtent(world.shape(y), pose.linear());
    if (pose.translation().z() - h > top + height || pose.translation().z() + h < top) continue;
    const Eigen::Vector3d d = pose.translation() - p;
    if (std::hypot(d.x(), d.y()) < r + outlineRadius(world.shape(y)) + kSpotClearance) return false;
  }
  return true;
}

}  // namespace

std::optional<Eigen::Vector3d> placePoint(const EvaluationContext& context, sim::BodyIndex held,
                                          sim::BodyIndex surface, std::string* error) {
  const auto top = keypoint(context, surface, "top", error);
  const auto grasp = keypoint(context, held, "grasp", error);
  const auto bottom = keypoint(context, held, "bottom", error);
  if (!top || !grasp || !bottom) return std::nullopt;
  const Eigen::Vector3d centre_spot = above(*top, grasp->z() - bottom->z());
  // A table (a fixture box) takes the object beside what stands on it: the free spot nearest
  // its top's centre. An object (a block to stack on) and a region (one object's place) are
  // placed on as they are.
  const sim::World& world = context.world;
  bool declared_top = false;  // a `top` the author put somewhere on purpose
  if (surface < context.scene.bodies.size())
    for (const auto& [symbol, offset] : context.scene.bodies[surface].keypoints)
      declared_top = declared_top || context.domain.nameOf(symbol) == "top";
  const bool table = world.role(surface) == model::BodyRole::Fixture &&
                     world.shape(surface).kind == model::Shape::Kind::Box && !declared_top;
  if (!table || world.role(held) != model::BodyRole::Object) return centre_spot;
  // Where the held object's centre is relative to the hand's grasp point, horizontally.
  Eigen::Vector3d offset = world.pose(held).translation() - *grasp;
  offset.z() = 0;
  const double height = 2 * verticalHalfExtent(world.shape(held), world.pose(held).linear());
  const double reach = 0.5 * std::hypot(world.shape(surface).size[0], world.shape(surface).size[1]);
  for (double ring = 0; ring <= reach; ring += kRingStep) {
    const int spots = ring == 0 ? 1 : kSpotsPerRing;
    for (int k = 0; k < spots; ++k) {
      const double angle = 2 * M_PI * k / spots;
      const Eigen::Vector3d hand =
          centre_spot + ring * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0);
      if (spotIsFree(world, held, surface, hand + offset, top->z(), height)) return hand;
    }
  }
  return centre_spot;  // no room: the hand goes to the centre and the motion meets what is there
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
