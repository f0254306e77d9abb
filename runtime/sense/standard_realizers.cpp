// Realizers of the standard senses: each first checks whether the sense already reads the wanted
// value (then it only pins what it relied on), and otherwise moves free bodies.
#include "runtime/sense/standard_realizers.h"

#include <algorithm>
#include <cmath>

#include "runtime/arm/base_primitives.h"
#include "runtime/sense/geometry.h"

namespace btgc::sense {

namespace {

std::string quoted(const sim::World& w, BodyIndex b) { return w.name(b); }

bool movable(RealizeContext& ctx, BodyIndex x, const std::string& why) {
  sim::World& w = ctx.world();
  if (w.role(x) != model::BodyRole::Object) {
    return ctx.fail(quoted(w, x) + " is a fixture and cannot be moved " + why);
  }
  if (ctx.pinned(x)) {
    return ctx.fail(quoted(w, x) + " would have to move " + why +
                    ", but another literal fixed where it is");
  }
  return true;
}

// The first object (in scene order) that is free-standing and clear: not held, nothing on it,
// not `a` or `b`, and not what either of them stands on. With `movable_only`, pinned objects are
// skipped (the object itself is about to move: into a hand, onto a surface).
std::optional<BodyIndex> clearObject(RealizeContext& ctx, BodyIndex a, BodyIndex b,
                                     bool movable_only) {
  sim::World& w = ctx.world();
  const SenseTolerances& tol = ctx.tolerances();
  for (BodyIndex y : w.bodies(model::BodyRole::Object)) {
    if (y == a || y == b || w.holder(y) || (movable_only && ctx.pinned(y))) continue;
    if (!nothingOn(w, y, tol)) continue;
    // Not what a or b stand on: they would be left hanging.
    if (restingOn(w, a, y, tol) || restingOn(w, b, y, tol)) continue;
    return y;
  }
  return std::nullopt;
}

// Moves x to a spot on any plain fixture whose centre satisfies `accept`, and pins it there.
bool relocate(RealizeContext& ctx, BodyIndex x, const RealizeContext::SpotTest& accept,
              const char* why) {
  if (!ctx.moveTo(x, {}, accept)) {
    return ctx.fail("no free spot puts " + quoted(ctx.world(), x) + " " + why);
  }
  ctx.pin(x);
  return true;
}

}  // namespace

bool realizeGrasped(RealizeContext& ctx, const SenseArgs& args, bool value) {
  sim::World& w = ctx.world();
  const BodyIndex r = args[0], x = args[1];
  const bool held = w.heldObject(r) == x;  // x may be in another hand as well
  if (held == value) {
    if (held) ctx.pin(x);
    return true;
  }
  if (value) {
    if (!movable(ctx, x, "into the hand of " + quoted(w, r))) return false;
    if (std::optional<BodyIndex> other = w.heldObject(r)) {
      if (!movable(ctx, *other, "out of the hand") || !ctx.moveAway(*other, {})) return false;
    }
    arm::placeInHandCarried(w, r, x);
    ctx.pin(x);
    return true;
  }
  return movable(ctx, x, "out of the hand") && ctx.moveAway(x, {});
}

bool realizeGripperEmpty(RealizeContext& ctx, const SenseArgs& args, bool value) {
  sim::World& w = ctx.world();
  const BodyIndex r = args[0];
  const std::optional<BodyIndex> held = w.heldObject(r);
  if (held.has_value() != value) {
    if (held) ctx.pin(*held);
    return true;
  }
  if (value) return movable(ctx, *held, "out of the hand") && ctx.moveAway(*held, {});
  const std::optional<BodyIndex> spare = clearObject(ctx, r, r, /*movable_only=*/true);
  if (!spare) return ctx.fail("no free object can fill the hand of " + quoted(w, r));
  arm::placeInHandCarried(w, r, *spare);
  ctx.pin(*spare);
  return true;
}

bool realizeRestingOn(RealizeContext& ctx, const SenseArgs& args, bool value) {
  sim::World& w = ctx.world();
  const BodyIndex x = args[0], s = args[1];
  const bool on = restingOn(w, x, s, ctx.tolerances());
  if (on == value) {
    if (on) ctx.pin(x);
    return true;
  }
  if (value) {
    if (!movable(ctx, x, "onto a support")) return false;
    // Whatever occupies the top of an object support has to go first.
    if (w.role(s) == model::BodyRole::Object) {
      for (BodyIndex y : objectsOn(w, s, ctx.tolerances())) {
        if (y == x) continue;
        if (!movable(ctx, y, "off a support") || !ctx.moveAway(y, {s})) return false;
      }
    }
    if (!ctx.placeOn(x, s)) return false;
    ctx.pin(x);
    return true;
  }
  if (!movable(ctx, x, "off a support")) return false;
  // Somewhere else on a fixture; failing that (s is the only surface), on top of a clear object.
  if (!ctx.moveAway(x, {s}, /*report=*/false)) {
    const std::optional<BodyIndex> base = clearObject(ctx, x, s, /*movable_only=*/false);
    if (!base)
      return ctx.fail("no place other than " + quoted(w, s) + " can carry " + quoted(w, x));
    if (!ctx.placeOn(x, *base)) return false;
  }
  ctx.pin(x);
  return true;
}

bool realizeNothingOn(RealizeContext& ctx, const SenseArgs& args, bool value) {
  sim::World& w = ctx.world();
  const BodyIndex s = args[0];
  const std::vector<BodyIndex> on = objectsOn(w, s, ctx.tolerances());
  if (on.empty() == value) return true;
  if (value) {
    for (BodyIndex y : on) {
      if (!movable(ctx, y, "off " + quoted(w, s)) || !ctx.moveAway(y, {s})) return false;
    }
    return true;
  }
  const std::optional<BodyIndex> spare = clearObject(ctx, s, s, /*movable_only=*/true);
  if (!spare) return ctx.fail("no free object can be put on " + quoted(w, s));
  if (!ctx.placeOn(*spare, s)) return false;
  ctx.pin(*spare);
  return true;
}

// A mobile robot is put where navigate would take it: at a stand-off pose in front of x, facing
// it, the torso at the height for working there (x in reach); or turned about on the spot (x
// behind it: out of reach). Only a fixture or a pinned object is reached this way; a free object
// moves as for a fixed robot.
bool placeMobileBase(RealizeContext& ctx, BodyIndex r, BodyIndex x, bool value) {
  sim::World& w = ctx.world();
  if (ctx.pinned(r))
    return ctx.fail(quoted(w, r) + " would have to drive, but another literal fixed where it is");
  const sim::PlanarPose was = w.basePlanarPose(r);
  if (value) {
    std::string reason;
    const auto pose = arm::standOffPose(w, r, x, arm::BaseMotionOptions{}, &reason);
    if (!pose) return ctx.fail(quoted(w, r) + " cannot be put in reach of " + quoted(w, x) + ": " + reason);
    w.setBasePose(r, *pose);
    const auto torso = arm::torsoJoint(w, r);
    const auto height = arm::torsoHeightFor(w, r, x);
    if (torso && height) {
      Eigen::VectorXd q = w.q(r);
      q[*torso] = *height;  // clamped into its range by the World
      w.setJointPositions(r, q);
    }
  } else {
    w.setBasePose(r, sim::PlanarPose{was.x, was.y, was.yaw + M_PI});
  }
  if (inReach(w, r, x, ctx.tolerances()) != value) {
    w.setBasePose(r, was);
    return ctx.fail("no base pose puts " + quoted(w, x) + (value ? " in" : " out of") +
                    " reach of " + quoted(w, r));
  }
  ctx.pin(r);
  return true;
}

bool realizeInReach(RealizeContext& ctx, const SenseArgs& args, bool value) {
  sim::World& w = ctx.world();
  const BodyIndex r = args[0], x = args[1];
  if (inReach(w, r, x, ctx.tolerances()) == value) {
    if (w.hasMobileBase(r)) ctx.pin(r);  // where it stands is what makes this hold
    return true;
  }
  if (w.hasMobileBase(r) && (w.role(x) != model::BodyRole::Object || ctx.pinned(x)))
    return placeMobileBase(ctx, r, x, value);
  if (!movable(ctx, x, value ? "into reach" : "out of reach")) return false;
  const Eigen::Vector3d base = w.basePose(r).translation();
  const SenseTolerances& tol = ctx.tolerances();
  auto accept = [&](const Eigen::Vector3d& c) {
    const double d = horizontalDistance(base, c);
    const bool inside = d >= tol.reach_min + 0.05 && d <= tol.reach_max - 0.05;
    const bool outside = d < tol.reach_min - 0.02 || d > tol.reach_max + 0.05;
    return value ? inside : outside;
  };
  return relocate(ctx, x, accept, value ? "in reach" : "out of reach");
}

bool realizeNear(RealizeContext& ctx, const SenseArgs& args, bool value) {
  sim::World& w = ctx.world();
  BodyIndex x = args[0], y = args[1];
  const double near = ctx.tolerances().near_distance;
  const bool is_near = horizontalDistance(w.pose(x).translation(), w.pose(y).translation()) <= near;
  if (is_near == value) return true;
  if (w.role(x) != model::BodyRole::Object || ctx.pinned(x)) std::swap(x, y);
  if (!movable(ctx, x, value ? "near another body" : "away from another body")) return false;
  const Eigen::Vector3d target = w.pose(y).translation();
  auto accept = [&](const Eigen::Vector3d& c) {
    const double d = horizontalDistance(target, c);
    return value ? d <= 0.8 * near : d > 1.5 * near;
  };
  return relocate(ctx, x, accept, value ? "near its partner" : "away from its partner");
}

}  // namespace btgc::sense
