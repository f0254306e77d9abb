// The senses of std/manipulation.btg. Each is a pure function of the world's physical state;
// docs/runtime.md ("Senses") states the same rules and tolerances for users.
#include <cmath>

#include "runtime/sense/geometry.h"
#include "runtime/sense/sense.h"
#include "runtime/sense/standard_realizers.h"

namespace btgc::sense {

bool atRest(const sim::World& world, BodyIndex x, const SenseTolerances& tol) {
  const sim::BodyVelocity v = world.velocity(x);
  return v.linear.norm() <= tol.rest_speed && v.angular.norm() <= tol.rest_spin;
}

// x rests on s: not held, x's bottom within support_gap of s's top, x's centre over s's footprint,
// and x at rest. A block on a block on the table rests on the block, not on the table (its bottom
// is a block's height above the table's top).
bool restingOn(const sim::World& world, BodyIndex x, BodyIndex s, const SenseTolerances& tol) {
  if (x == s || world.role(x) != model::BodyRole::Object || world.holder(x)) return false;
  if (std::abs(bottomOf(world, x) - topOf(world, s)) > tol.support_gap) return false;
  if (!overFootprint(world, s, world.pose(x).translation())) return false;
  return atRest(world, x, tol);
}

// Nothing is on s: no object other than s, and not held, has its bottom within support_gap of
// s's top while its outline overlaps s's footprint by more than clear_inset. Moving objects count
// (a block being dropped onto s already occupies it); a held object never does.
std::vector<BodyIndex> objectsOn(const sim::World& world, BodyIndex s, const SenseTolerances& tol) {
  std::vector<BodyIndex> out;
  const double top = topOf(world, s);
  for (BodyIndex y : world.bodies(model::BodyRole::Object)) {
    if (y == s || world.holder(y)) continue;
    if (std::abs(bottomOf(world, y) - top) > tol.support_gap) continue;
    if (overlapsFootprint(world, y, s, tol.clear_inset)) out.push_back(y);
  }
  return out;
}

bool nothingOn(const sim::World& world, BodyIndex s, const SenseTolerances& tol) {
  return objectsOn(world, s, tol).empty();
}

// x is in reach of r: x's centre lies in a horizontal annulus [reach_min, reach_max] around r's
// base, at most reach_height above or below it. For a mobile base: the base stands still and x
// lies ahead of it, within the mobile annulus and height band.
bool inReach(const sim::World& world, BodyIndex r, BodyIndex x, const SenseTolerances& tol) {
  if (world.hasMobileBase(r)) {
    const sim::PlanarPose v = world.basePlanarVelocity(r);
    if (std::hypot(v.x, v.y) > tol.base_rest_speed || std::abs(v.yaw) > tol.base_rest_turn)
      return false;
    const sim::PlanarPose base = world.basePlanarPose(r);
    const Eigen::Vector3d p = world.pose(x).translation();
    const double dx = p.x() - base.x, dy = p.y() - base.y, d = std::hypot(dx, dy);
    const double bearing = std::remainder(std::atan2(dy, dx) - base.yaw, 2 * M_PI);
    const double h = p.z() - world.basePose(r).translation().z();
    return d >= tol.mobile_reach_min && d <= tol.mobile_reach_max &&
           std::abs(bearing) <= tol.mobile_reach_bearing && h >= tol.mobile_reach_low &&
           h <= tol.mobile_reach_high;
  }
  const Eigen::Vector3d base = world.basePose(r).translation();
  const Eigen::Vector3d p = world.pose(x).translation();
  const double d = horizontalDistance(base, p);
  return d >= tol.reach_min && d <= tol.reach_max && std::abs(p.z() - base.z()) <= tol.reach_height;
}

void addStandardSenses(SenseRegistry& registry) {
  using A = SenseArg;
  // Realizer stages: grasps first (they decide which objects are in a hand), then supports
  // bottom-up, then clearing surfaces, then filling an empty hand, then reach, each moving only
  // what earlier stages left free.
  registry.add({"grasped",
                {A::Robot, A::Object},
                [](const sim::World& w, const SenseArgs& a, const SenseTolerances&) {
                  return w.heldObject(a[0]) == a[1];
                },
                realizeGrasped,
                0,
                "x is welded to r's hand (the assisted grasp is engaged)"});
  registry.add({"gripper_empty",
                {A::Robot},
                [](const sim::World& w, const SenseArgs& a, const SenseTolerances&) {
                  return !w.heldObject(a[0]).has_value();
                },
                realizeGripperEmpty,
                3,
                "r's hand holds no object"});
  registry.add({"resting_on",
                {A::Object, A::Body},
                [](const sim::World& w, const SenseArgs& a, const SenseTolerances& t) {
                  return restingOn(w, a[0], a[1], t);
                },
                realizeRestingOn,
                1,
                "x is not held, its bottom is within 1 cm of s's top, its centre is over s, and "
                "it is at rest",
                /*support_relation=*/true});
  registry.add({"nothing_on",
                {A::Body},
                [](const sim::World& w, const SenseArgs& a, const SenseTolerances& t) {
                  return nothingOn(w, a[0], t);
                },
                realizeNothingOn,
                2,
                "no free object lies on s's top"});
  registry.add({"in_reach",
                {A::Robot, A::Body},
                [](const sim::World& w, const SenseArgs& a, const SenseTolerances& t) {
                  return inReach(w, a[0], a[1], t);
                },
                realizeInReach,
                4,
                "x is within the reach annulus around r's base"});
  registry.add({"near",
                {A::Body, A::Body},
                [](const sim::World& w, const SenseArgs& a, const SenseTolerances& t) {
                  return a[0] != a[1] &&
                         horizontalDistance(w.pose(a[0]).translation(),
                                            w.pose(a[1]).translation()) <= t.near_distance;
                },
                realizeNear,
                4,
                "the centres of x and y are within 15 cm horizontally"});
}

}  // namespace btgc::sense
