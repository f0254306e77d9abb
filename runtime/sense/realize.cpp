#include "runtime/sense/realize.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "runtime/sense/geometry.h"

namespace btgc::sense {

namespace {

constexpr double kDrop = 0.001;         // m: objects are set this far above their support
constexpr double kClearance = 0.015;    // m: gap kept between objects set down side by side
constexpr double kRobotKeepOut = 0.15;  // m: radius around a robot base where nothing is set
constexpr int kSpotTries = 400;
// How much wider than its support an object may be set up stacked on it (per footprint axis,
// the narrower with the narrower). Wider stacks are not ones anybody builds, and the contact
// model holds them up only with stiff, slow contacts: a 10 kg bin balanced on a 2.4 cm lego
// simulated 30 times slower than real time.
constexpr double kMaxOverhang = 3.0;

double yawOf(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d r = pose.linear();
  return std::atan2(r(1, 0), r(0, 0));
}

Eigen::Isometry3d upright(const Eigen::Vector3d& centre, double yaw) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translate(centre);
  pose.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return pose;
}

// Radius of the circle that holds the object's outline, seen from above.
double outlineRadius(const sim::World& world, BodyIndex x) {
  const Eigen::Vector3d h = halfExtents(world.shape(x));
  return std::hypot(h.x(), h.y());
}

// Whether s is wide enough to carry x stacked on it (kMaxOverhang).
bool carries(const sim::World& world, BodyIndex s, BodyIndex x) {
  const Eigen::Vector3d hx = halfExtents(world.shape(x)), hs = halfExtents(world.shape(s));
  const double x_small = std::min(hx.x(), hx.y()), x_large = std::max(hx.x(), hx.y());
  const double s_small = std::min(hs.x(), hs.y()), s_large = std::max(hs.x(), hs.y());
  return x_small <= kMaxOverhang * s_small && x_large <= kMaxOverhang * s_large;
}

bool isRegion(const sim::World& world, BodyIndex b) {
  return world.shape(b).kind == model::Shape::Kind::Region;
}

}  // namespace

RealizeContext::RealizeContext(sim::World& world, const SenseTolerances& tolerances,
                               std::uint64_t seed)
    : world_(world), tolerances_(tolerances), rng_(seed) {}

bool RealizeContext::fail(std::string reason) {
  problems_.push_back(std::move(reason));
  return false;
}

bool RealizeContext::spotIsFree(BodyIndex x, BodyIndex s, const Eigen::Vector3d& centre) const {
  const double rx = outlineRadius(world_, x);
  for (BodyIndex y : world_.bodies(model::BodyRole::Object)) {
    if (y == x || world_.holder(y)) continue;
    const double ry = outlineRadius(world_, y);
    if (horizontalDistance(world_.pose(y).translation(), centre) < rx + ry + kClearance) {
      return false;
    }
  }
  if (world_.role(s) == model::BodyRole::Fixture && !world_.keepsButtonFree(s, centre, rx))
    return false;
  const double x_bottom = centre.z() - halfExtents(world_.shape(x)).z();
  const double x_top = centre.z() + halfExtents(world_.shape(x)).z();
  for (BodyIndex f : world_.bodies(model::BodyRole::Fixture)) {
    if (f == s || !overFootprint(world_, f, centre, rx + kClearance)) continue;
    // Keep regions free unless a region is where x is meant to go.
    if (isRegion(world_, f)) return false;
    // Nor set x into a fixture that stands on s (a board on the table): x would straddle its
    // edge, which the contact model does not hold still (edges do not collide).
    if (bottomOf(world_, f) < x_top && topOf(world_, f) > x_bottom) return false;
  }
  for (BodyIndex r : world_.bodies(model::BodyRole::Robot)) {
    if (horizontalDistance(world_.basePose(r).translation(), centre) < kRobotKeepOut + rx) {
      return false;
    }
  }
  return true;
}

std::optional<Eigen::Isometry3d> RealizeContext::findSpot(BodyIndex x, BodyIndex s,
                                                          const SpotTest& accept) {
  const model::Shape::Kind kind = world_.shape(s).kind;
  if (kind == model::Shape::Kind::Urdf) return std::nullopt;
  const Eigen::Isometry3d s_pose = world_.pose(s);
  const Eigen::Vector3d hs = halfExtents(world_.shape(s));
  const double hz = halfExtents(world_.shape(x)).z();
  const double z = topOf(world_, s) + hz + kDrop;
  const double rx = outlineRadius(world_, x);
  // Keep x's outline on the surface when it fits, else at least its centre.
  const double ux = std::max(0.0, hs.x() - rx), uy = std::max(0.0, hs.y() - rx);
  const double yaw = yawOf(world_.pose(x));
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < kSpotTries; ++i) {
    // Regions hold one object: try their centre first.
    Eigen::Vector3d local(0, 0, 0);
    if (i > 0 || kind != model::Shape::Kind::Region) local = {unit(rng_) * ux, unit(rng_) * uy, 0};
    Eigen::Vector3d centre = s_pose * local;
    centre.z() = z;
    if (!overFootprint(world_, s, centre)) continue;  // a disc's corners
    if (accept && !accept(centre)) continue;
    if (!spotIsFree(x, s, centre)) continue;
    return upright(centre, yaw);
  }
  return std::nullopt;
}

bool RealizeContext::placeOn(BodyIndex x, BodyIndex s) {
  if (world_.role(s) == model::BodyRole::Object) {
    if (world_.holder(s))
      return fail(world_.name(x) + " cannot be put on " + world_.name(s) + ", which is held");
    if (!carries(world_, s, x))
      return fail(world_.name(s) + " is too small to carry " + world_.name(x));
    const Eigen::Isometry3d s_pose = world_.pose(s);
    Eigen::Vector3d centre = s_pose.translation();
    centre.z() = topOf(world_, s) + halfExtents(world_.shape(x)).z() + kDrop;
    world_.setObjectPose(x, upright(centre, yawOf(s_pose)));
    return true;
  }
  std::optional<Eigen::Isometry3d> spot = findSpot(x, s);
  if (!spot) return fail("no free spot for " + world_.name(x) + " on " + world_.name(s));
  world_.setObjectPose(x, *spot);
  return true;
}

bool RealizeContext::moveTo(BodyIndex x, const std::vector<BodyIndex>& avoid,
                            const SpotTest& accept) {
  for (BodyIndex f : world_.bodies(model::BodyRole::Fixture)) {
    if (isRegion(world_, f) || std::count(avoid.begin(), avoid.end(), f)) continue;
    if (std::optional<Eigen::Isometry3d> spot = findSpot(x, f, accept)) {
      world_.setObjectPose(x, *spot);
      return true;
    }
  }
  return false;
}

bool RealizeContext::moveAway(BodyIndex x, const std::vector<BodyIndex>& avoid, bool report) {
  auto well_in_reach = [&](const Eigen::Vector3d& c) {
    for (BodyIndex r : world_.bodies(model::BodyRole::Robot)) {
      const double d = horizontalDistance(world_.basePose(r).translation(), c);
      // A margin inside the sensed annulus so that policies can still act on x there.
      if (d >= tolerances_.reach_min + 0.1 && d <= tolerances_.reach_max - 0.1) return true;
    }
    return world_.bodies(model::BodyRole::Robot).empty();
  };
  if (moveTo(x, avoid, well_in_reach) || moveTo(x, avoid, {})) return true;
  return report && fail("no free spot to move " + world_.name(x) + " to");
}

// ---------- realizeState

namespace {

struct Item {
  model::GroundLiteral literal;
  SenseCall call;
  int depth = 0;        // support relations: how many supports are placed below
  bool region = false;  // support relations: s is a region (placed before plain surfaces)
};

std::vector<model::GroundLiteral> allOtherAtoms(const sim::World& world,
                                                const PredicateSensor& sensor,
                                                const std::vector<model::GroundLiteral>& given) {
  const model::Domain& domain = sensor.domain();
  const model::TaskSet& set = sensor.taskSet();
  // Only predicates the models or the task set talk about have a symbolic truth to match.
  std::vector<bool> used(domain.predicates.size(), false);
  auto mark = [&](model::PredicateId p) {
    if (p < used.size()) used[p] = true;
  };
  for (const model::ActionSchema& action : domain.actions) {
    for (const model::LiteralSet* part : {&action.pre, &action.add, &action.del}) {
      for (const model::Literal& l : part->literals) mark(l.predicate);
    }
  }
  for (const model::GroundLiteral& l : set.init) mark(l.predicate);
  for (const model::Task& task : set.tasks) {
    for (const model::GroundLiteral& l : task.goal) mark(l.predicate);
  }
  std::vector<model::GroundLiteral> out;
  for (model::PredicateId p = 0; p < domain.predicates.size(); ++p) {
    const model::Predicate& predicate = domain.predicates[p];
    if (!predicate.sense || !used[p]) continue;
    std::vector<std::vector<model::ObjectIndex>> choices;
    for (const model::Parameter& param : predicate.params) {
      choices.push_back(domain.objectsOfType(set, param.type.object_type));
    }
    std::vector<model::ObjectIndex> args(choices.size());
    // Odometer over the argument choices.
    std::vector<std::size_t> at(choices.size(), 0);
    bool empty = std::any_of(choices.begin(), choices.end(), [](auto& c) { return c.empty(); });
    while (!empty) {
      for (std::size_t i = 0; i < choices.size(); ++i) args[i] = choices[i][at[i]];
      const bool listed = std::any_of(given.begin(), given.end(), [&](const auto& g) {
        return g.predicate == p && g.args == args;
      });
      // Atoms over fixtures and robots only are facts of the scene: nothing can change them.
      std::optional<SenseCall> call = listed ? std::nullopt : sensor.call(p, args);
      const bool movable =
          call && std::any_of(call->bodies.begin(), call->bodies.end(), [&](BodyIndex b) {
            return world.role(b) == model::BodyRole::Object;
          });
      if (movable) {
        model::GroundLiteral lit;
        lit.predicate = p;
        lit.args = args;
        lit.negated = true;
        out.push_back(lit);
      }
      std::size_t i = 0;
      for (; i < at.size(); ++i) {
        if (++at[i] < choices[i].size()) break;
        at[i] = 0;
      }
      if (i == at.size()) break;
    }
  }
  return out;
}

}  // namespace

RealizeResult realizeState(sim::World& world, const PredicateSensor& sensor,
                           const std::vector<model::GroundLiteral>& literals,
                           const RealizeOptions& options) {
  const model::Domain& domain = sensor.domain();
  const model::TaskSet& set = sensor.taskSet();
  RealizeContext ctx(world, sensor.tolerances(), options.seed);
  RealizeResult result;

  std::vector<model::GroundLiteral> wanted = literals;
  if (options.closed_world) {
    for (model::GroundLiteral& l : allOtherAtoms(world, sensor, literals))
      wanted.push_back(std::move(l));
  }

  std::vector<Item> items;
  for (const model::GroundLiteral& lit : wanted) {
    std::optional<SenseCall> call = sensor.call(lit.predicate, lit.args);
    if (!call) {
      result.problems.push_back(domain.toString(lit, set) + " cannot be sensed");
      continue;
    }
    items.push_back(Item{lit, *call});
  }
  // Supports first: x's depth is one more than the depth of what it is asked to rest on.
  std::map<BodyIndex, BodyIndex> support;
  for (const Item& item : items) {
    if (item.call.sense->support_relation && !item.literal.negated) {
      support[item.call.bodies[0]] = item.call.bodies[1];
    }
  }
  for (Item& item : items) {
    if (!item.call.sense->support_relation) continue;
    BodyIndex b = item.call.bodies[1];
    for (std::size_t guard = 0; support.count(b) && guard < support.size(); ++guard) {
      ++item.depth;
      b = support[b];
    }
    item.region = isRegion(world, item.call.bodies[1]);
  }
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
    auto key = [](const Item& i) {
      return std::make_tuple(i.call.sense->stage, i.literal.negated, i.depth, !i.region);
    };
    return key(a) < key(b);
  });

  for (const Item& item : items) {
    if (!item.call.sense->realize) {
      if (sensor.evaluate(world, item.call) == item.literal.negated) {
        ctx.fail("no realizer for " + item.call.sense->name);
      }
      continue;
    }
    item.call.sense->realize(ctx, item.call.bodies, !item.literal.negated);
  }
  if (options.settle_time > 0) world.settle(options.settle_time);

  for (const std::string& p : ctx.problems()) result.problems.push_back(p);
  for (const Item& item : items) {
    if (sensor.evaluate(world, item.call) == item.literal.negated) {
      model::GroundLiteral positive = item.literal;
      positive.negated = false;
      result.problems.push_back(domain.toString(positive, set) + " reads " +
                                (item.literal.negated ? "true" : "false") + " after the set-up");
    }
  }
  result.ok = result.problems.empty();
  return result;
}

}  // namespace btgc::sense
