// Realizers: setting a world up so that given predicates hold (or do not), so that a trial can
// start from any consistent symbolic state. Positions come from the scene's geometry, not from
// bookkeeping: after the set-up the world settles and every requested literal is sensed again.
//
// realizeState() processes the literals sense by sense in the registry's stage order (grasps,
// supports bottom-up, emptiness, reach); each placement pins the bodies it used so that later
// realizers move only what is still free. Random choices (free spots on a surface) come from one
// generator seeded by the caller.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "runtime/sense/sense.h"

namespace btgc::sense {

// The state of one set-up: the world being arranged, pinned bodies, problems, randomness.
class RealizeContext {
 public:
  RealizeContext(sim::World& world, const SenseTolerances& tolerances, std::uint64_t seed);

  sim::World& world() { return world_; }
  const SenseTolerances& tolerances() const { return tolerances_; }
  std::mt19937_64& rng() { return rng_; }

  bool pinned(BodyIndex body) const { return pinned_.count(body) > 0; }
  void pin(BodyIndex body) { pinned_.insert(body); }

  // Puts object x upright on s: centred on s's top when s is an object, else at a free spot of
  // s (a region: its centre when free). False (with a problem) when there is no room.
  bool placeOn(BodyIndex x, BodyIndex s);
  // Where an object's centre may go (a spot's acceptance test); empty: anywhere free.
  using SpotTest = std::function<bool(const Eigen::Vector3d& centre)>;
  // A free upright pose for x on support fixture s whose centre satisfies `accept`.
  std::optional<Eigen::Isometry3d> findSpot(BodyIndex x, BodyIndex s, const SpotTest& accept = {});
  // Moves object x to the first free spot `accept` takes on a plain fixture (no region, which x
  // would occupy) that is none of `avoid`. False, and nothing moves, when there is none.
  bool moveTo(BodyIndex x, const std::vector<BodyIndex>& avoid, const SpotTest& accept);
  // moveTo preferring spots well inside a robot's reach; records a problem (unless !report) when
  // there is no room at all.
  bool moveAway(BodyIndex x, const std::vector<BodyIndex>& avoid, bool report = true);

  // Records why a literal could not be realized; returns false for `return ctx.fail(...)`.
  bool fail(std::string reason);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  bool spotIsFree(BodyIndex x, BodyIndex s, const Eigen::Vector3d& centre) const;

  sim::World& world_;
  const SenseTolerances& tolerances_;
  std::mt19937_64 rng_;
  std::set<BodyIndex> pinned_;
  std::vector<std::string> problems_;
};

struct RealizeOptions {
  std::uint64_t seed = 0;
  double settle_time = 0.3;  // s of simulated time after the set-up, before verification
  // Also make every other sensable atom of the task set false (closed world), as a trial's start
  // state requires. Atoms that already read false cost nothing. Left as they are: atoms over
  // fixtures and robots only (InReach(panda, table)), facts of the scene that nothing can change,
  // and atoms of predicates that no action, init or goal mentions (they have no symbolic truth).
  bool closed_world = false;
};

struct RealizeResult {
  bool ok = false;
  // Literals that could not be realized or do not read as requested after settling, with why.
  std::vector<std::string> problems;
};

// Arranges `world` (normally fresh from the scene) so that each literal holds as given: a
// negated literal must read false. Literals whose predicate cannot be sensed are problems.
RealizeResult realizeState(sim::World& world, const PredicateSensor& sensor,
                           const std::vector<model::GroundLiteral>& literals,
                           const RealizeOptions& options = {});

}  // namespace btgc::sense
