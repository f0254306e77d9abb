// Private to runtime/sim: open-top bins, the scene shape `bin(x, y, z, wall)` (model::Shape with
// wall > 0): a floor and four walls of thickness `wall` inside an x × y × z outline, as one rigid
// body. Contact sees the five plates (so what is put in rests on the floor between the walls);
// everything that reads the outline (tops, footprints, grasp widths) sees the box. The interior
// is the space the plates enclose, up to the rim (docs/decisions/013-movable-containers.md).
#pragma once

#include <vector>

#include "runtime/sim/world_impl.h"

namespace btgc::sim {

inline bool isBin(const model::Shape& shape) {
  return shape.kind == model::Shape::Kind::Box && shape.wall > 0;
}

// The floor and the four walls, each a box solid of `body` on `mobod`; X_BS is the bin's outline
// centre in the mobilized body's frame (identity for an object, the scene pose for a fixture).
void addBinSolids(std::vector<ContactSolid>& solids, BodyIndex body,
                  SimTK::MobilizedBodyIndex mobod, const SimTK::Transform& X_BS,
                  const model::Shape& shape, bool is_static);

// `mass` spread evenly over the five plates: the mass centre sits below the outline's centre
// (the floor), and the inertia is that of a hollow box, about the outline's centre.
SimTK::MassProperties binMassProperties(const model::Shape& shape, double mass);

// The interior in the bin's own frame: centred over the floor, between the walls, up to the rim.
World::Interior binInterior(const model::Shape& shape);

}  // namespace btgc::sim
