#include "runtime/sense/household_senses.h"

#include <algorithm>
#include <cmath>

#include "runtime/sense/geometry.h"

namespace btgc::sense {

std::optional<double> openFraction(const sim::World& world, BodyIndex fixture) {
  if (world.role(fixture) != model::BodyRole::Fixture) return std::nullopt;
  const auto joint = world.articulation(fixture);
  if (!joint || !(joint->upper > joint->lower)) return std::nullopt;
  return (joint->position - joint->lower) / (joint->upper - joint->lower);
}

bool insideOf(const sim::World& world, BodyIndex x, BodyIndex c) {
  if (x == c || world.role(x) != model::BodyRole::Object || world.holder(x)) return false;
  if (world.role(c) == model::BodyRole::Robot) return false;
  // A URDF fixture's `inside` link, or a bin's space between its walls (fixture or object).
  const auto interior = world.interior(c);
  if (!interior) return false;
  const Eigen::Vector3d local = interior->pose.inverse() * world.pose(x).translation();
  return (local.cwiseAbs() - interior->half_extents).maxCoeff() <= 0;
}

namespace {

bool realizeArticulation(RealizeContext& ctx, BodyIndex c, double fraction, const char* what) {
  sim::World& w = ctx.world();
  const auto joint = w.articulation(c);
  if (!joint) return ctx.fail(w.name(c) + " has no door or drawer to " + what);
  w.setArticulation(c, joint->lower + fraction * (joint->upper - joint->lower));
  return true;
}

bool realizeDoorOpen(RealizeContext& ctx, const SenseArgs& a, bool value) {
  const auto fraction = openFraction(ctx.world(), a[0]);
  if (!fraction) return ctx.fail(ctx.world().name(a[0]) + " has no door or drawer to open");
  if ((*fraction >= kOpenFraction) == value) return true;
  double open = kRealizedOpen;
  const auto joint = ctx.world().articulation(a[0]);
  if (joint && joint->revolute && joint->upper > joint->lower)
    open = std::clamp(kRealizedDoorOpenAngle / (joint->upper - joint->lower), kOpenFraction + 0.02,
                      kRealizedOpen);
  return realizeArticulation(ctx, a[0], value ? open : 0.0, value ? "open" : "close");
}

bool realizeDoorClosed(RealizeContext& ctx, const SenseArgs& a, bool value) {
  const auto fraction = openFraction(ctx.world(), a[0]);
  if (!fraction) return ctx.fail(ctx.world().name(a[0]) + " has no door or drawer to close");
  if ((*fraction <= kClosedFraction) == value) return true;
  // Not closed: left ajar, which is not open either (door_open may still open it fully).
  return realizeArticulation(ctx, a[0], value ? 0.0 : kRealizedAjar, value ? "close" : "open");
}

// A body without a switch is neither on nor off: asked for either not to hold, it already
// does (a random start for Cook Meal asks it of every table, whose fixture type IsSwitchedOn
// takes); asked for either to hold, it cannot.
bool realizeSwitch(RealizeContext& ctx, BodyIndex d, bool on, bool holds_now, bool wanted) {
  sim::World& w = ctx.world();
  if (holds_now == wanted) return true;
  if (!w.hasSwitch(d)) return ctx.fail(w.name(d) + " has no switch (a `button` keypoint or link)");
  w.setSwitchedOn(d, on);
  return true;
}

// A free spot on the floor of c's interior for x (upright, turned like the interior), clear of
// the other objects inside by 1 cm.
std::optional<Eigen::Isometry3d> interiorSpot(RealizeContext& ctx, BodyIndex x, BodyIndex c) {
  sim::World& w = ctx.world();
  const auto interior = w.interior(c);
  if (!interior) return std::nullopt;
  const Eigen::Vector3d half = halfExtents(w.shape(x));
  const Eigen::Vector3d room = interior->half_extents - half - Eigen::Vector3d::Constant(0.01);
  if (room.x() < 0 || room.y() < 0 || 2 * half.z() > 2 * interior->half_extents.z()) return std::nullopt;
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int attempt = 0; attempt < 50; ++attempt) {
    // The middle first, then random spots.
    const Eigen::Vector3d local(attempt ? room.x() * unit(ctx.rng()) : 0,
                                attempt ? room.y() * unit(ctx.rng()) : 0,
                                -interior->half_extents.z() + half.z() + 0.001);
    Eigen::Isometry3d pose = interior->pose;
    pose.translation() = interior->pose * local;
    bool free = true;
    for (BodyIndex y : w.bodies(model::BodyRole::Object)) {
      if (y == x || y == c || w.holder(y)) continue;  // a bin's outline holds the spot
      const Eigen::Vector3d gap = (w.pose(y).translation() - pose.translation()).cwiseAbs() -
                                  worldHalfExtents(w, y) - half;
      if (gap.maxCoeff() < 0.01) free = false;
    }
    if (free) return pose;
  }
  return std::nullopt;
}

bool realizeInside(RealizeContext& ctx, const SenseArgs& a, bool value) {
  sim::World& w = ctx.world();
  const BodyIndex x = a[0], c = a[1];
  // What is inside a movable bin stays where it is only while the bin does: the bin is pinned
  // with it (its own support comes first: `inside` is a support relation).
  auto pinBoth = [&] {
    ctx.pin(x);
    if (w.role(c) == model::BodyRole::Object) ctx.pin(c);
  };
  if (insideOf(w, x, c) == value) {
    if (value) pinBoth();
    return true;
  }
  if (w.role(x) != model::BodyRole::Object) return ctx.fail(w.name(x) + " is a fixture");
  if (ctx.pinned(x))
    return ctx.fail(w.name(x) + " would have to move " + (value ? "into " : "out of ") +
                    w.name(c) + ", but another literal fixed where it is");
  if (!value) return ctx.moveAway(x, {c});
  if (!w.interior(c))
    return ctx.fail(w.name(c) + " has no inside (a URDF `inside` link or a bin(x, y, z, wall))");
  const auto spot = interiorSpot(ctx, x, c);
  if (!spot) return ctx.fail("no room for " + w.name(x) + " inside " + w.name(c));
  w.setObjectPose(x, *spot);
  pinBoth();
  return true;
}

// Liquid levels as fractions of the vessel's capacity (docs/worlds.md). The three levels
// partition [0, 1] — a vessel is always in exactly one, as the symbolic models assume — and the
// bands are symmetric, so when a vessel pours into an empty one of the same size the source
// leaves "full" in the same instant the target leaves "empty": there is no moment in between in
// which a reactive tree would see neither a pour's preconditions nor its effects.
constexpr double kFullAbove = 0.75, kEmptyBelow = 0.25;

enum class Level { Full, Half, Empty };

bool atLevel(const sim::World& w, BodyIndex v, Level level) {
  if (!w.isVessel(v)) return false;
  const double f = w.liquidVolume(v) / w.liquidCapacity(v);
  switch (level) {
    case Level::Full: return f > kFullAbove;
    case Level::Half: return f >= kEmptyBelow && f <= kFullAbove;
    case Level::Empty: return f < kEmptyBelow;
  }
  return false;
}

bool realizeLevel(RealizeContext& ctx, BodyIndex v, Level level, bool value) {
  sim::World& w = ctx.world();
  if (!w.isVessel(v)) return ctx.fail(w.name(v) + " is not a vessel (it has no `mouth` keypoint)");
  if (atLevel(w, v, level) == value) return true;
  // True: that level; false: the neighbouring level (half for full and empty, empty for half).
  const double fraction = value ? (level == Level::Full ? 1.0 : level == Level::Half ? 0.5 : 0.0)
                                : (level == Level::Half ? 0.0 : 0.5);
  w.setLiquidVolume(v, fraction * w.liquidCapacity(v));
  return true;
}

void addLevel(SenseRegistry& registry, const char* name, Level level, const char* summary) {
  registry.add({name,
                {SenseArg::Object},
                [level](const sim::World& w, const SenseArgs& a, const SenseTolerances&) {
                  return atLevel(w, a[0], level);
                },
                [level](RealizeContext& ctx, const SenseArgs& a, bool value) {
                  return realizeLevel(ctx, a[0], level, value);
                },
                0,
                summary});
}

}  // namespace

void addHouseholdSenses(SenseRegistry& registry) {
  registry.add({"heated",
                {SenseArg::Object},
                [](const sim::World& w, const SenseArgs& a, const SenseTolerances&) {
                  return w.heat(a[0]) >= kHeatedAfter;
                },
                [](RealizeContext& ctx, const SenseArgs& a, bool value) {
                  ctx.world().setHeat(a[0], value ? kHeatedAfter : 0.0);
                  return true;
                },
                0,
                "x has spent at least 5 s inside a switched-on appliance"});
  addLevel(registry, "liquid_full", Level::Full, "v holds more than 75 % of its capacity");
  addLevel(registry, "liquid_half", Level::Half, "v holds 25-75 % of its capacity");
  addLevel(registry, "liquid_empty", Level::Empty, "v holds less than 25 % of its capacity");
  using A = SenseArg;
  registry.add({"inside",
                {A::Object, A::Body},
                [](const sim::World& w, const SenseArgs& a, const SenseTolerances&) {
                  return insideOf(w, a[0], a[1]);
                },
                realizeInside,
                1,
                "x is not held and its centre lies in c's interior box",
                /*support_relation=*/true});
  registry.add({"door_open",
                {A::Body},
                [](const sim::World& w, const SenseArgs& a, const SenseTolerances&) {
                  const auto f = openFraction(w, a[0]);
                  return f && *f >= kOpenFraction;
                },
                realizeDoorOpen,
                0,
                "c's door or drawer is open by at least half of its range"});
  registry.add({"door_closed",
                {A::Body},
                [](const sim::World& w, const SenseArgs& a, const SenseTolerances&) {
                  const auto f = openFraction(w, a[0]);
                  return f && *f <= kClosedFraction;
                },
                realizeDoorClosed,
                0,
                "c's door or drawer is within 5 % of its range of shut"});
  registry.add({"switched_on",
                {A::Body},
                [](const sim::World& w, const SenseArgs& a, const SenseTolerances&) {
                  return w.switchedOn(a[0]);
                },
                [](RealizeContext& ctx, const SenseArgs& a, bool value) {
                  const sim::World& w = ctx.world();
                  return realizeSwitch(ctx, a[0], value, w.switchedOn(a[0]), value);
                },
                0,
                "d's switch is on (a press toggles it)"});
  registry.add({"switched_off",
                {A::Body},
                [](const sim::World& w, const SenseArgs& a, const SenseTolerances&) {
                  return w.hasSwitch(a[0]) && !w.switchedOn(a[0]);
                },
                [](RealizeContext& ctx, const SenseArgs& a, bool value) {
                  const sim::World& w = ctx.world();
                  return realizeSwitch(ctx, a[0], !value,
                                       w.hasSwitch(a[0]) && !w.switchedOn(a[0]), value);
                },
                0,
                "d has a switch and it is off"});
}

}  // namespace btgc::sense
