// The pour rule: liquid in vessels (objects with a `mouth` keypoint) flows out when they are
// tilted and into the vessel whose mouth is underneath. A world rule between integrator steps,
// like the press rule of switches; the numbers are in docs/worlds.md.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "runtime/sim/world_impl.h"

namespace btgc::sim {
namespace {

constexpr double kPourRate = 0.25;       // of the source's capacity per second, at most
constexpr double kCatchDepth = 0.30;     // m: how far below a mouth a catching mouth may be
constexpr double kCatchMargin = 0.005;   // m beyond the catching vessel's radius

double shapeVolume(const model::Shape& shape) {
  const model::Vec3& s = shape.size;
  switch (shape.kind) {
    case model::Shape::Kind::Box: return s[0] * s[1] * s[2];
    case model::Shape::Kind::Cylinder: return M_PI * s[0] * s[0] * s[1];
    case model::Shape::Kind::Sphere: return 4.0 / 3.0 * M_PI * s[0] * s[0] * s[0];
    default: return 0;
  }
}

// The horizontal radius within which a vessel's mouth catches what pours onto it.
double catchRadius(const model::Shape& shape) {
  const model::Vec3& s = shape.size;
  switch (shape.kind) {
    case model::Shape::Kind::Box: return std::min(s[0], s[1]) / 2;
    default: return s[0];
  }
}

}  // namespace

void World::Impl::addVessel(BodyIndex index, const model::SceneBody& body) {
  if (!keypoint_mouth.valid()) return;
  for (const auto& [key, offset] : body.keypoints)
    if (key == keypoint_mouth) {
      VesselState vessel;
      vessel.mouth = SimTK::Vec3(offset[0], offset[1], offset[2]);
      vessel.capacity = shapeVolume(body.shape);
      vessels[index] = vessel;
    }
}

void World::Impl::updateLiquids(double dt) {
  if (vessels.empty() || !(dt > 0)) return;
  const SimTK::State& s = state();
  for (auto& [index, source] : vessels) {
    if (source.volume <= 0) continue;
    const SimTK::Transform& X_GO = matter.getMobilizedBody(object(index).mobod).getBodyTransform(s);
    const double up = std::clamp(X_GO.R().z()[2], -1.0, 1.0);
    const double tilt = std::acos(up);  // 0 upright, pi upside down
    const double keep = source.capacity * (1 - tilt / M_PI);
    if (source.volume <= keep) continue;
    const double out = std::min(source.volume - keep, kPourRate * source.capacity * dt);
    source.volume -= out;
    // Into the highest catching mouth below this one.
    const SimTK::Vec3 from = X_GO * source.mouth;
    VesselState* target = nullptr;
    double best_z = -1e9;
    for (auto& [other, vessel] : vessels) {
      if (other == index) continue;
      const SimTK::Vec3 mouth =
          matter.getMobilizedBody(object(other).mobod).getBodyTransform(s) * vessel.mouth;
      const double dx = mouth[0] - from[0], dy = mouth[1] - from[1];
      const double below = from[2] - mouth[2];
      if (below < -0.01 || below > kCatchDepth) continue;
      if (std::hypot(dx, dy) > catchRadius(bodies[other].shape) + kCatchMargin) continue;
      if (mouth[2] > best_z) {
        best_z = mouth[2];
        target = &vessel;
      }
    }
    if (!target) {
      spilled += out;
      continue;
    }
    const double room = target->capacity - target->volume;
    target->volume += std::min(out, room);
    spilled += std::max(0.0, out - room);
  }
}

// ---------- World API

bool World::isVessel(BodyIndex object) const { return impl_->vessels.count(object) > 0; }

double World::liquidCapacity(BodyIndex vessel) const {
  auto found = impl_->vessels.find(vessel);
  return found == impl_->vessels.end() ? 0.0 : found->second.capacity;
}

double World::liquidVolume(BodyIndex vessel) const {
  auto found = impl_->vessels.find(vessel);
  return found == impl_->vessels.end() ? 0.0 : found->second.volume;
}

void World::setLiquidVolume(BodyIndex vessel, double volume) {
  auto found = impl_->vessels.find(vessel);
  if (found == impl_->vessels.end())
    throw std::invalid_argument("'" + name(vessel) + "' is not a vessel (it has no `mouth`)");
  found->second.volume = std::clamp(volume, 0.0, found->second.capacity);
}

std::optional<Eigen::Vector3d> World::mouthPoint(BodyIndex vessel) const {
  auto found = impl_->vessels.find(vessel);
  if (found == impl_->vessels.end()) return std::nullopt;
  return pose(vessel) * toEigen(found->second.mouth);
}

double World::spilledVolume() const { return impl_->spilled; }

}  // namespace btgc::sim
