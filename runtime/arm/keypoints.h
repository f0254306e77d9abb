// Keypoints of bodies, computed from the world's CURRENT state each time a step asks:
//   x.center  the body frame's origin (the geometric centre of boxes, cylinders, spheres)
//   x.top     the centre of the body's highest face: centre + its vertical half-extent
//             (whatever its orientation); for a region, its centre
//   x.bottom  centre − the vertical half-extent
//   x.grasp   the point the hand welds to (sim::World::graspPoint: the scene's `grasp`
//             keypoint when declared, else the centre)
// A keypoint declared on the body in the scene (SceneBody::keypoints, body-frame offsets) wins
// over the built-in meaning of its name.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>

#include "compiler/model/domain.h"
#include "runtime/sim/world.h"

namespace btgc::arm {

struct EvaluationContext {
  const sim::World& world;
  const model::Domain& domain;
  const model::Scene& scene;
};

// The keypoint in the world frame; nullopt and *error when the body has no such keypoint.
std::optional<Eigen::Vector3d> keypoint(const EvaluationContext& context, sim::BodyIndex body,
                                        std::string_view name, std::string* error);

// How far the body extends above (and below) its centre along world z, for its current pose.
double verticalHalfExtent(const model::Shape& shape, const Eigen::Matrix3d& rotation);

// above(p, d) = p + d·z.
Eigen::Vector3d above(const Eigen::Vector3d& p, double distance);
// place_point(x, s): where the hand goes for the object it holds, x, to sit on s: s.top raised
// by x's grasp point's height above x's bottom (from x's current pose).
std::optional<Eigen::Vector3d> placePoint(const EvaluationContext& context, sim::BodyIndex held,
                                          sim::BodyIndex surface, std::string* error);

// inside_point(x, c): where the hand goes for the held x to stand on the floor of c's interior
// (a URDF fixture's `inside` box); for a body without an interior, place_point(x, c).
std::optional<Eigen::Vector3d> insidePoint(const EvaluationContext& context, sim::BodyIndex held,
                                           sim::BodyIndex container, std::string* error);
// out_of(c, p, d): p moved d out of c's opening (from the interior's centre towards its
// `opening` link: out of a cabinet's front, up out of a drawer); above(p, d) without one.
Eigen::Vector3d outOf(const EvaluationContext& context, sim::BodyIndex container,
                      const Eigen::Vector3d& p, double distance);

}  // namespace btgc::arm
