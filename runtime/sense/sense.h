// Senses: the world tests that predicates bind to (`predicate On(x, s) sense resting_on(x, s)`),
// computed from the physical state of a sim::World — poses, velocities, contacts, weld states —
// never from symbolic bookkeeping. Each sense also has realizers that make it true or false when
// a trial scenario is set up (runtime/sense/realize.h).
//
// All senses live in one SenseRegistry, keyed by the name the .btg `sense` declaration uses.
// standardSenses() registers those of std/manipulation.btg in one explicit function; a later
// vocabulary (drawers, switches...) adds its own with SenseRegistry::add.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "compiler/diagnostics/diagnostics.h"
#include "compiler/model/domain.h"
#include "runtime/sim/world.h"

namespace btgc::sense {

using sim::BodyIndex;
using SenseArgs = std::vector<BodyIndex>;  // scene bodies, one per sense parameter

// The tolerances of the standard senses (docs/runtime.md, "Senses", explains each).
struct SenseTolerances {
  double support_gap = 0.01;    // m: |bottom of x - top of s| for x to rest on s
  double rest_speed = 0.3;      // m/s: x moving faster is not at rest
  double rest_spin = 3.0;       // rad/s
  double clear_inset = 0.002;   // m: footprints must overlap by more than this to occupy s
  double reach_min = 0.20;      // m: horizontal distance from the robot base...
  double reach_max = 0.78;      // m: ...within which an object is in reach
  double reach_height = 0.60;   // m: |height of x above the base| for in_reach
  double near_distance = 0.15;  // m: horizontal distance between centres for near(x, y)
  // in_reach for a robot on a mobile base (docs/worlds.md, "Mobile base"): the base stands
  // still and x's centre lies ahead of it, in the annulus and height band the arm works in.
  double mobile_reach_min = 0.30;      // m: the base's footprint radius
  double mobile_reach_max = 0.80;      // m: horizontally from the base's centre
  double mobile_reach_low = -0.10;     // m: height of x above the base's origin, from ...
  double mobile_reach_high = 1.40;     // m: ... to
  double mobile_reach_bearing = 1.05;  // rad (60°) either side of the heading
  double base_rest_speed = 0.05;       // m/s: a base moving faster reaches nothing
  double base_rest_turn = 0.10;        // rad/s
};

class RealizeContext;  // realize.h

// A realizer changes the world so that the sense has `value` for `args`, moving only bodies that
// the context has not pinned; false when it cannot (the reason goes to the context).
using Realizer = std::function<bool(RealizeContext&, const SenseArgs& args, bool value)>;

// What a sense argument must be: a robot, a free object, or any non-robot body (a fixture, a
// region or an object: something that can be a support).
enum class SenseArg : std::uint8_t { Robot, Object, Body };

struct SenseDefinition {
  std::string name;  // as declared in .btg: "resting_on"
  std::vector<SenseArg> params;
  std::function<bool(const sim::World&, const SenseArgs&, const SenseTolerances&)> test;
  Realizer realize;
  int stage = 0;        // realizers run in ascending stage order (grasps before placements...)
  std::string summary;  // one line for docs and --help: "x rests on s's top, at rest, not held"
  // (x, s) where x is carried by s: realizeState places supports before what they carry.
  bool support_relation = false;
};

class SenseRegistry {
 public:
  void add(SenseDefinition sense);  // replaces a sense of the same name
  const SenseDefinition* find(const std::string& name) const;
  std::vector<const SenseDefinition*> all() const;  // by name

 private:
  std::map<std::string, SenseDefinition> senses_;
};

// resting_on, grasped, gripper_empty, nothing_on, in_reach, near.
void addStandardSenses(SenseRegistry& registry);
const SenseRegistry& standardSenses();

// ---- predicates -> senses, for one task set

// A ground predicate as the world sees it: which sense, on which scene bodies.
struct SenseCall {
  const SenseDefinition* sense = nullptr;
  SenseArgs bodies;
};

// Binds the predicates of a task set to senses. A predicate without a `sense`, or bound to a
// sense the runtime does not implement, cannot be sensed: call() yields nullopt and diagnose()
// says why (callers diagnose the predicates a run actually needs).
class PredicateSensor {
 public:
  PredicateSensor(const model::Domain& domain, const model::TaskSet& set,
                  const SenseRegistry& registry = standardSenses(),
                  SenseTolerances tolerances = {});

  // Reports why a ground predicate cannot be sensed (at `where`); false when it can.
  bool diagnose(model::PredicateId predicate, const std::vector<model::ObjectIndex>& args,
                Span where, DiagnosticSink& diags) const;

  // The sense call for a ground predicate; nullopt when it cannot be sensed (no sense binding,
  // an unimplemented sense, or an argument that is a symbolic object without a scene body).
  std::optional<SenseCall> call(model::PredicateId predicate,
                                const std::vector<model::ObjectIndex>& args) const;
  std::optional<bool> holds(const sim::World& world, model::PredicateId predicate,
                            const std::vector<model::ObjectIndex>& args) const;
  bool evaluate(const sim::World& world, const SenseCall& call) const;

  const model::Domain& domain() const { return domain_; }
  const model::TaskSet& taskSet() const { return set_; }
  const SenseTolerances& tolerances() const { return tolerances_; }
  const SenseRegistry& registry() const { return registry_; }

 private:
  const model::Domain& domain_;
  const SenseRegistry& registry_;
  const model::TaskSet& set_;
  SenseTolerances tolerances_;
  std::vector<const SenseDefinition*> by_predicate_;  // null: not sensable
};

}  // namespace btgc::sense
