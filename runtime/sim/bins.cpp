#include "runtime/sim/bins.h"

#include "runtime/sim/contact_force.h"

namespace btgc::sim {
namespace {

struct Plate {
  SimTK::Vec3 centre, half;  // in the bin's frame (origin at the outline's centre)
};

// Floor, the two long walls (±y) on it, the two end walls (±x) between those.
std::vector<Plate> platesOf(const model::Shape& shape) {
  const double x = shape.size[0] / 2, y = shape.size[1] / 2, z = shape.size[2] / 2;
  const double t = shape.wall, wall_half_height = z - t / 2, wall_z = t / 2;
  return {
      {{0, 0, -z + t / 2}, {x, y, t / 2}},
      {{0, y - t / 2, wall_z}, {x, t / 2, wall_half_height}},
      {{0, -(y - t / 2), wall_z}, {x, t / 2, wall_half_height}},
      {{x - t / 2, 0, wall_z}, {t / 2, y - t, wall_half_height}},
      {{-(x - t / 2), 0, wall_z}, {t / 2, y - t, wall_half_height}},
  };
}

}  // namespace

void addBinSolids(std::vector<ContactSolid>& solids, BodyIndex body,
                  SimTK::MobilizedBodyIndex mobod, const SimTK::Transform& X_BS,
                  const model::Shape& shape, bool is_static) {
  for (const Plate& plate : platesOf(shape))
    solids.push_back(boxSolid(body, mobod, X_BS * SimTK::Transform(plate.centre), plate.half,
                              is_static));
}

SimTK::MassProperties binMassProperties(const model::Shape& shape, double mass) {
  const std::vector<Plate> plates = platesOf(shape);
  double volume = 0;
  for (const Plate& p : plates) volume += 8 * p.half[0] * p.half[1] * p.half[2];
  SimTK::Vec3 centre(0);
  SimTK::Inertia inertia(0);  // about the outline's centre
  for (const Plate& p : plates) {
    const double m = mass * 8 * p.half[0] * p.half[1] * p.half[2] / volume;
    centre += m * p.centre;
    const SimTK::Inertia about_own_centre(m * SimTK::UnitInertia::brick(p.half));
    inertia += about_own_centre.shiftFromMassCenter(p.centre, m);
  }
  return SimTK::MassProperties(mass, centre / mass, inertia);
}

World::Interior binInterior(const model::Shape& shape) {
  const double t = shape.wall;
  World::Interior interior;
  interior.pose.translation() = Eigen::Vector3d(0, 0, t / 2);
  interior.half_extents = Eigen::Vector3d(shape.size[0] / 2 - t, shape.size[1] / 2 - t,
                                          shape.size[2] / 2 - t / 2);
  return interior;
}

}  // namespace btgc::sim
