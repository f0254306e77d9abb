// Private to runtime/sim: contact between boxes, spheres and the floor, written as a Simbody
// Force::Custom because Simbody 3.7 silently ignores brick-brick contact (docs/decisions/006).
//
// Each solid's probe points (box corners and a lattice on its faces, inset by kProbeInset) are tested against the other
// solids' volumes (expanded by the same amount, so a resting box sits at its true height).
// Normal force: Hunt–Crossley, f = k·x·(1 + c·ẋ). Friction: an elastic stiction anchor per
// contact point (tangential spring k_t = k, damper), capped at μ·f; the anchors live in an
// auto-update discrete variable that Simbody commits once per accepted step.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "runtime/sim/world_impl.h"

namespace btgc::sim {

inline constexpr double kProbeInset = 1e-3;   // m
inline constexpr double kProbeSpacing = 0.02;  // m, target spacing of box probe points

// The solids that stand for scene shapes. `half` are half extents (box), radius (sphere).
ContactSolid boxSolid(BodyIndex body, SimTK::MobilizedBodyIndex mobod, const SimTK::Transform& X_BS,
                      const SimTK::Vec3& half, bool is_static);
ContactSolid sphereSolid(BodyIndex body, SimTK::MobilizedBodyIndex mobod,
                         const SimTK::Transform& X_BS, double radius, bool is_static);
// A cylinder (axis along z) probes with 8 points on each rim and is probed as its bounding box.
ContactSolid cylinderSolid(BodyIndex body, SimTK::MobilizedBodyIndex mobod,
                           const SimTK::Transform& X_BS, double radius, double height,
                           bool is_static);
ContactSolid floorSolid(double height);

// Probe points within `tolerance` of touching (depth > -tolerance), for the force (tolerance 0)
// and for the senses. X_GS receives each solid's pose in ground.
std::vector<ContactPoint> findContactPoints(const std::vector<ContactSolid>& solids,
                                            const SimTK::SimbodyMatterSubsystem& matter,
                                            const SimTK::State& state, double tolerance,
                                            std::vector<SimTK::Transform>* X_GS = nullptr);
// The same into `points` (cleared first), for the force: evaluated at every step, it reuses the
// caller's storage instead of allocating. Points come ordered by (probe solid, target, probe).
void findContactPoints(const std::vector<ContactSolid>& solids,
                       const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& state,
                       double tolerance, std::vector<ContactPoint>& points,
                       std::vector<SimTK::Transform>& X_GS);

struct ContactParameters {
  double stiffness = 2e4;            // N/m per point
  double dissipation = 30;           // s/m
  double friction = 0.6;
  // N·s/m per corner-equivalent point. 20 (as first tried) made the tangential modes the
  // stiffest of the system: the stable step fell to ~0.4 ms; 5 keeps stacks as still.
  double tangential_damping = 5;
};

class ContactForce : public SimTK::Force::Custom::Implementation {
 public:
  // (key, anchor in the target's frame), sorted by key: the contact points come in key order,
  // so a vector is rebuilt at every evaluation without allocating and searched by bisection.
  using Anchors = std::vector<std::pair<std::uint64_t, SimTK::Vec3>>;

  ContactForce(const std::vector<ContactSolid>& solids, const SimTK::SimbodyMatterSubsystem& matter,
               const SimTK::GeneralForceSubsystem& forces, const ContactParameters& parameters)
      : solids_(solids), matter_(matter), forces_(forces), parameters_(parameters) {}

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
  void realizeTopology(SimTK::State& state) const override;

  // Forgets all stiction anchors (after a teleport).
  void clearAnchors(SimTK::State& state) const;

 private:
  const std::vector<ContactSolid>& solids_;
  const SimTK::SimbodyMatterSubsystem& matter_;
  const SimTK::GeneralForceSubsystem& forces_;
  ContactParameters parameters_;
  mutable SimTK::DiscreteVariableIndex anchors_index_;
  // Scratch space reused by every evaluation.
  mutable std::vector<SimTK::Transform> poses_;
  mutable std::vector<ContactPoint> points_;
  mutable std::vector<SimTK::SpatialVec> velocities_;
  mutable std::vector<SimTK::Vec3> origins_;
  mutable std::vector<char> fetched_;
};

}  // namespace btgc::sim
