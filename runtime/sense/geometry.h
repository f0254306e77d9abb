// Geometry of scene bodies for the senses and realizers: extents, tops, bottoms and footprints,
// computed from the body's current pose in the world. Private to runtime/sense.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "runtime/sim/world.h"

namespace btgc::sense {

// Half extents of a shape in its own frame (region: its area, zero height; robots: zero).
Eigen::Vector3d halfExtents(const model::Shape& shape);
// Half extents of the body's world-aligned bounding box at its current pose.
Eigen::Vector3d worldHalfExtents(const sim::World& world, sim::BodyIndex body);
double bottomOf(const sim::World& world, sim::BodyIndex body);
double topOf(const sim::World& world, sim::BodyIndex body);
// Whether the world point p lies over the top face of s (vertical projection), with `margin`
// added to the footprint (negative: shrink). Regions, boxes: a rectangle in s's frame;
// cylinders: a disc; spheres: a small disc around the top.
bool overFootprint(const sim::World& world, sim::BodyIndex s, const Eigen::Vector3d& p,
                   double margin = 0);
// Whether the bounding rectangle of x overlaps s's footprint by more than `inset` on both axes.
bool overlapsFootprint(const sim::World& world, sim::BodyIndex x, sim::BodyIndex s, double inset);
// Horizontal distance between two points.
double horizontalDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace btgc::sense
