// Symbolic execution: a Backend whose world is a set of ground atoms. A Condition leaf holds iff
// its atom is in the state; an Action leaf runs for a configurable number of RUNNING ticks and
// then, if its preconditions held when it started, applies its add/del and succeeds (else it
// fails at once). An optional disturbance — a seeded "other agent" — flips atoms between ticks,
// which is how reactivity is tested.
//
// The ground model is a small plain struct (atom ids for pre/add/del) so that any grounding —
// the planner's, a test's — can feed it. SymbolicModel is immutable and shared by many runs;
// SymbolicBackend is one run's state (the Drake split again).
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "runtime/bt/bt.h"

namespace btgc::bt {

using AtomId = std::uint32_t;

struct GroundAtom {
  model::PredicateId predicate = model::kNone;
  std::vector<model::ObjectIndex> args;
  bool operator==(const GroundAtom& o) const { return predicate == o.predicate && args == o.args; }
};

// Interns ground atoms; ids are assigned in insertion order (0, 1, 2...), so a planner that
// inserts its atoms in its own id order gets the same ids here.
class AtomTable {
 public:
  AtomId intern(const GroundAtom& atom);
  std::optional<AtomId> find(model::PredicateId predicate,
                             const std::vector<model::ObjectIndex>& args) const;
  const GroundAtom& atom(AtomId id) const { return atoms_.at(id); }
  std::size_t size() const { return atoms_.size(); }

 private:
  struct Hash {
    std::size_t operator()(const GroundAtom& atom) const;
  };
  std::vector<GroundAtom> atoms_;
  std::unordered_map<GroundAtom, AtomId, Hash> index_;
};

// One ground action: the Action leaf (action id + object args) it answers, and its model.
struct GroundActionModel {
  model::ActionId action = model::kNone;
  std::vector<model::ObjectIndex> args;
  std::vector<AtomId> pre;         // must hold at start
  std::vector<AtomId> pre_absent;  // must not hold at start (negative preconditions)
  std::vector<AtomId> add;
  std::vector<AtomId> del;  // applied before add, as in STRIPS
};

struct SymbolicModel {
  AtomTable atoms;
  std::vector<GroundActionModel> actions;
  // Optional names for traces and failure reasons ("Clear(b)" instead of "atom 3").
  LeafNames names;
};

// A state: the atoms that hold (closed world).
class SymbolicState {
 public:
  SymbolicState() = default;
  explicit SymbolicState(const std::vector<AtomId>& atoms) {
    for (AtomId a : atoms) set(a, true);
  }
  bool has(AtomId atom) const { return atom < bits_.size() && bits_[atom]; }
  void set(AtomId atom, bool value);
  std::vector<AtomId> atoms() const;  // ascending
  bool operator==(const SymbolicState& o) const { return atoms() == o.atoms(); }

 private:
  std::vector<bool> bits_;
};

// The other agent. Scripted flips are exact (for golden tests); random flips are seeded.
struct Disturbance {
  struct Flip {
    std::size_t after_tick = 0;  // applied between tick `after_tick` and the next one
    AtomId atom = 0;
    bool value = false;
  };
  std::vector<Flip> script;
  std::vector<AtomId> random_atoms;  // atoms the agent may flip at random
  double flip_probability = 0;       // per atom per tick
  std::size_t max_random_flips = 0;  // so that runs can still finish
  std::uint64_t seed = 0;
};

struct SymbolicOptions {
  unsigned running_ticks = 1;  // ticks an action reports RUNNING before it completes
};

// What happened to an action execution, in order (the symbolic "plan" that was executed).
struct ActionEvent {
  enum class Kind : std::uint8_t { Started, Succeeded, Failed, Halted } kind = Kind::Started;
  std::size_t tick = 0;   // 1-based tick during which it happened
  std::size_t model = 0;  // index into SymbolicModel::actions; npos when there is none
  model::ActionId action = model::kNone;
  std::vector<model::ObjectIndex> args;
};

class SymbolicBackend final : public Backend {
 public:
  // `model` must outlive the backend.
  SymbolicBackend(const SymbolicModel& model, SymbolicState initial, SymbolicOptions options = {},
                  Disturbance disturbance = {});

  bool holds(const model::BtNode& condition) override;
  std::unique_ptr<ActionRun> startAction(const model::BtNode& action) override;
  double time() const override { return time_; }
  void advance(double dt) override;
  void addTraceFields(nlohmann::ordered_json& line) const override;  // "state": ["On(a, b)", ...]

  const SymbolicState& state() const { return state_; }
  SymbolicState& mutableState() { return state_; }  // for tests that disturb by hand
  const std::vector<ActionEvent>& events() const { return events_; }
  std::string atomName(AtomId atom) const;
  // The ground model an Action leaf refers to, if any.
  std::optional<std::size_t> findAction(model::ActionId action,
                                        const std::vector<model::ObjectIndex>& args) const;

 private:
  friend class SymbolicActionRun;
  const SymbolicModel& model_;
  SymbolicState state_;
  SymbolicOptions options_;
  Disturbance disturbance_;
  std::mt19937_64 rng_;
  std::size_t random_flips_ = 0;
  std::size_t tick_ = 1;  // the tick in progress (1-based)
  double time_ = 0;
  std::vector<ActionEvent> events_;
  std::unordered_multimap<model::ActionId, std::size_t> by_action_;
};

}  // namespace btgc::bt
