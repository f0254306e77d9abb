#include "runtime/sim/contact_force.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace btgc::sim {
namespace {

// Probe points on a box's surface: a lattice of 3 to 5 points per edge (corners, edge and face
// points), inset. Corners alone are not enough: two equal boxes stacked a few mm off-centre in
// x and y would share only two diagonal corners and tip over that line.
std::vector<SimTK::Vec3> boxSurfacePoints(const SimTK::Vec3& half) {
  int n[3];
  for (int a = 0; a < 3; ++a)
    n[a] = std::clamp(static_cast<int>(std::ceil(2 * half[a] / kProbeSpacing)) + 1, 3, 5);
  SimTK::Vec3 h = half - SimTK::Vec3(kProbeInset);
  std::vector<SimTK::Vec3> points;
  for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < n[1]; ++j)
      for (int k = 0; k < n[2]; ++k) {
        bool surface = i == 0 || j == 0 || k == 0 || i == n[0] - 1 || j == n[1] - 1 || k == n[2] - 1;
        if (!surface) continue;
        points.emplace_back(h[0] * (2.0 * i / (n[0] - 1) - 1), h[1] * (2.0 * j / (n[1] - 1) - 1),
                            h[2] * (2.0 * k / (n[2] - 1) - 1));
      }
  return points;
}

std::uint64_t anchorKey(const ContactPoint& p) {
  return (std::uint64_t{p.probe_solid} << 40) | (std::uint64_t{p.target_solid} << 20) | p.probe;
}

// Is `p` (in the target solid's frame) within `tolerance` of the target's expanded volume?
bool probeTarget(const ContactSolid& target, const SimTK::Vec3& p, double tolerance,
                 SimTK::Vec3& normal, double& depth) {
  switch (target.volume) {
    case ContactSolid::Volume::Box: {
      depth = std::numeric_limits<double>::infinity();
      for (int a = 0; a < 3; ++a) {
        double d = target.half_extents[a] + kProbeInset - std::abs(p[a]);
        if (d < -tolerance) return false;
        if (d < depth) {
          depth = d;
          normal = SimTK::Vec3(0);
          normal[a] = p[a] >= 0 ? 1 : -1;
        }
      }
      return true;
    }
    case ContactSolid::Volume::Sphere: {
      double r = p.norm();
      depth = target.half_extents[0] + kProbeInset - r;
      if (depth < -tolerance) return false;
      normal = r > 1e-12 ? p / r : SimTK::Vec3(0, 0, 1);
      return true;
    }
    case ContactSolid::Volume::HalfSpace:
      depth = target.half_extents[2] + kProbeInset - p[2];
      normal = SimTK::Vec3(0, 0, 1);
      return depth >= -tolerance;
  }
  return false;
}

}  // namespace

ContactSolid boxSolid(BodyIndex body, SimTK::MobilizedBodyIndex mobod, const SimTK::Transform& X_BS,
                      const SimTK::Vec3& half, bool is_static) {
  ContactSolid s;
  s.volume = ContactSolid::Volume::Box;
  s.body = body;
  s.mobod = mobod;
  s.X_BS = X_BS;
  s.half_extents = half;
  s.probes = boxSurfacePoints(half);
  std::size_t largest_face = 0;
  for (int a = 0; a < 3; ++a) {
    std::size_t on_face = 0;
    for (const SimTK::Vec3& p : s.probes) on_face += p[a] > 0 && p[a] >= half[a] - 2 * kProbeInset;
    largest_face = std::max(largest_face, on_face);
  }
  s.point_weight = 4.0 / static_cast<double>(largest_face);
  s.bounding_radius = half.norm();
  s.is_static = is_static;
  return s;
}

ContactSolid sphereSolid(BodyIndex body, SimTK::MobilizedBodyIndex mobod,
                         const SimTK::Transform& X_BS, double radius, bool is_static) {
  ContactSolid s;
  s.volume = ContactSolid::Volume::Sphere;
  s.body = body;
  s.mobod = mobod;
  s.X_BS = X_BS;
  s.half_extents = SimTK::Vec3(radius, 0, 0);
  // 26 points: the axis, edge and corner directions of a cube, on the (inset) sphere.
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z)
        if (x || y || z) s.probes.push_back(SimTK::Vec3(x, y, z).normalize() * (radius - kProbeInset));
  s.bounding_radius = radius;
  s.is_static = is_static;
  return s;
}

ContactSolid cylinderSolid(BodyIndex body, SimTK::MobilizedBodyIndex mobod,
                           const SimTK::Transform& X_BS, double radius, double height,
                           bool is_static) {
  ContactSolid s = boxSolid(body, mobod, X_BS, SimTK::Vec3(radius, radius, height / 2), is_static);
  s.probes.clear();
  double r = radius - kProbeInset, hz = height / 2 - kProbeInset;
  for (int i = 0; i < 8; ++i) {
    double a = i * SimTK::Pi / 4;
    s.probes.emplace_back(r * std::cos(a), r * std::sin(a), -hz);
    s.probes.emplace_back(r * std::cos(a), r * std::sin(a), hz);
  }
  s.point_weight = 0.5;  // 8 points per rim
  return s;
}

ContactSolid floorSolid(double height) {
  ContactSolid s;
  s.volume = ContactSolid::Volume::HalfSpace;
  s.body = kFloor;
  s.mobod = SimTK::GroundIndex;
  s.half_extents = SimTK::Vec3(0, 0, height);
  s.bounding_radius = std::numeric_limits<double>::infinity();
  s.is_static = true;
  return s;
}

std::vector<ContactPoint> findContactPoints(const std::vector<ContactSolid>& solids,
                                            const SimTK::SimbodyMatterSubsystem& matter,
                                            const SimTK::State& state, double tolerance,
                                            std::vector<SimTK::Transform>* poses) {
  std::vector<ContactPoint> points;
  std::vector<SimTK::Transform> local;
  findContactPoints(solids, matter, state, tolerance, points, poses ? *poses : local);
  return points;
}

void findContactPoints(const std::vector<ContactSolid>& solids,
                       const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& state,
                       double tolerance, std::vector<ContactPoint>& points,
                       std::vector<SimTK::Transform>& X_GS) {
  points.clear();
  X_GS.resize(solids.size());
  for (std::size_t i = 0; i < solids.size(); ++i)
    X_GS[i] = solids[i].mobod == SimTK::GroundIndex
                  ? solids[i].X_BS
                  : matter.getMobilizedBody(solids[i].mobod).getBodyTransform(state) * solids[i].X_BS;

  for (std::uint32_t i = 0; i < solids.size(); ++i) {
    const ContactSolid& probe = solids[i];
    if (probe.probes.empty()) continue;
    for (std::uint32_t j = 0; j < solids.size(); ++j) {
      const ContactSolid& target = solids[j];
      if (i == j || (probe.is_static && target.is_static) || probe.mobod == target.mobod) continue;
      // The parts of one articulated fixture (a door and its carcass) do not collide.
      if (probe.body == target.body && probe.body != kFloor) continue;
      // Each pair is probed one way only, the smaller solid into the larger (ties: by index):
      // probing both ways would double the stiffness of a face-on-face contact (and halve the
      // stable step).
      if (target.volume != ContactSolid::Volume::HalfSpace &&
          (probe.bounding_radius > target.bounding_radius ||
           (probe.bounding_radius == target.bounding_radius && i > j)))
        continue;
      if (target.volume != ContactSolid::Volume::HalfSpace) {
        double reach = probe.bounding_radius + target.bounding_radius + kProbeInset + tolerance;
        if ((X_GS[i].p() - X_GS[j].p()).normSqr() > reach * reach) continue;
      }
      SimTK::Transform X_TP = ~X_GS[j] * X_GS[i];
      // Only probes near the target can touch it: compare in the probe solid's frame first,
      // which spares the transform of most of a big fixture's probes.
      bool bounded = target.volume != ContactSolid::Volume::HalfSpace;
      SimTK::Vec3 target_centre = bounded ? ~X_TP * SimTK::Vec3(0) : SimTK::Vec3(0);
      double near = target.bounding_radius + kProbeInset + tolerance;
      for (std::uint32_t k = 0; k < probe.probes.size(); ++k) {
        if (bounded && (probe.probes[k] - target_centre).normSqr() > near * near) continue;
        SimTK::Vec3 normal;
        double depth = 0;
        if (!probeTarget(target, X_TP * probe.probes[k], tolerance, normal, depth)) continue;
        ContactPoint c;
        c.probe_solid = i;
        c.target_solid = j;
        c.probe = k;
        c.point = X_GS[i] * probe.probes[k];
        c.normal = SimTK::UnitVec3(X_GS[j].R() * normal);
        c.depth = depth;
        points.push_back(c);
      }
    }
  }
}

void ContactForce::realizeTopology(SimTK::State& state) const {
  anchors_index_ = state.allocateAutoUpdateDiscreteVariable(
      forces_.getMySubsystemIndex(), SimTK::Stage::Dynamics, new SimTK::Value<Anchors>(),
      SimTK::Stage::Velocity);
}

void ContactForce::clearAnchors(SimTK::State& state) const {
  SimTK::Value<Anchors>::updDowncast(
      state.updDiscreteVariable(forces_.getMySubsystemIndex(), anchors_index_))
      .upd()
      .clear();
}

void ContactForce::calcForce(const SimTK::State& state,
                             SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                             SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  const SimTK::SubsystemIndex subsystem = forces_.getMySubsystemIndex();
  const Anchors& anchors =
      SimTK::Value<Anchors>::downcast(state.getDiscreteVariable(subsystem, anchors_index_)).get();
  Anchors& next = SimTK::Value<Anchors>::updDowncast(
                      state.updDiscreteVarUpdateValue(subsystem, anchors_index_))
                      .upd();
  next.clear();

  const ContactParameters& p = parameters_;
  std::vector<SimTK::Transform>& X_GS = poses_;
  std::vector<ContactPoint>& points = points_;
  findContactPoints(solids_, matter_, state, 0, points, X_GS);
  // Velocities of the solids' bodies (ground frame, about each body origin), fetched once.
  std::vector<SimTK::SpatialVec>& V_GB = velocities_;
  std::vector<SimTK::Vec3>& origin = origins_;
  std::vector<char>& fetched = fetched_;
  V_GB.assign(solids_.size(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
  origin.assign(solids_.size(), SimTK::Vec3(0));
  fetched.assign(solids_.size(), 0);
  auto bodyMotion = [&](std::uint32_t i) {
    if (!fetched[i] && solids_[i].mobod != SimTK::GroundIndex) {
      const SimTK::MobilizedBody& body = matter_.getMobilizedBody(solids_[i].mobod);
      V_GB[i] = body.getBodyVelocity(state);
      origin[i] = body.getBodyOriginLocation(state);
    }
    fetched[i] = 1;
  };
  auto stationVelocity = [&](std::uint32_t i, const SimTK::Vec3& point) {
    return V_GB[i][1] + V_GB[i][0] % (point - origin[i]);
  };
  auto apply = [&](std::uint32_t i, const SimTK::Vec3& point, const SimTK::Vec3& force) {
    if (solids_[i].mobod == SimTK::GroundIndex) return;
    body_forces[solids_[i].mobod] += SimTK::SpatialVec((point - origin[i]) % force, force);
  };

  for (const ContactPoint& c : points) {
    if (c.depth <= 0) continue;
    const ContactSolid& probe = solids_[c.probe_solid];
    bodyMotion(c.probe_solid);
    bodyMotion(c.target_solid);
    SimTK::Vec3 v_rel = stationVelocity(c.probe_solid, c.point) - stationVelocity(c.target_solid, c.point);
    const SimTK::Vec3 n = c.normal;
    double vn = ~v_rel * n;  // > 0: separating
    const double k = p.stiffness * probe.point_weight;
    double fn = k * c.depth * (1 - p.dissipation * vn);
    if (fn <= 0) continue;

    // Stiction anchor: where this point first touched, fixed in the target solid.
    const SimTK::Transform& X_GT = X_GS[c.target_solid];
    std::uint64_t key = anchorKey(c);
    auto found = std::lower_bound(
        anchors.begin(), anchors.end(), key,
        [](const std::pair<std::uint64_t, SimTK::Vec3>& a, std::uint64_t k) { return a.first < k; });
    SimTK::Vec3 anchor =
        found != anchors.end() && found->first == key ? X_GT * found->second : c.point;
    SimTK::Vec3 d = c.point - anchor;
    d -= (~d * n) * n;
    SimTK::Vec3 vt = v_rel - vn * n;
    SimTK::Vec3 ft = -k * d - p.tangential_damping * probe.point_weight * vt;
    double cap = p.friction * fn, magnitude = ft.norm();
    if (magnitude > cap) {
      ft *= cap / magnitude;
      anchor = c.point + ft / k;  // the anchor slides along with the point
    }
    next.emplace_back(key, ~X_GT * anchor);  // keys increase: `next` stays sorted

    SimTK::Vec3 f = fn * n + ft;
    apply(c.probe_solid, c.point, f);
    apply(c.target_solid, c.point, -f);
  }
  state.markDiscreteVarUpdateValueRealized(subsystem, anchors_index_);
}

}  // namespace btgc::sim
