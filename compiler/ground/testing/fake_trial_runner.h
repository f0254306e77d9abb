// A TrialRunner over a symbolic "true world" instead of physics, so that every part of the
// grounding engine can be tested in milliseconds. The world decides which arrangements exist
// (realize) and what a policy really does (execute); the hidden truth lives there, the engine
// only ever sees sensed start and end states, as with the simulation.
#pragma once

#include <atomic>
#include <optional>
#include <random>
#include <string>

#include "compiler/ground/trial.h"

namespace btgc::ground::testing {

struct FakeOutcome {
  State end;
  bool succeeded = true;
  std::string failure_reason;
  double error = 0;  // reported as "position_error_m"
  // When atoms first read false / true while the policy ran (a watched trial); empty: unwatched.
  std::vector<std::pair<Atom, double>> first_false, first_true;
};

class FakeWorld {
 public:
  virtual ~FakeWorld() = default;
  // A consistent arrangement where request.start holds; nullopt (with `problem`) when none.
  virtual std::optional<State> realize(const TrialRequest& request, std::mt19937_64& rng,
                                       std::string& problem) const = 0;
  virtual FakeOutcome execute(const TrialRequest& request, const State& start,
                              std::mt19937_64& rng) const = 0;
  virtual bool senses(model::PredicateId predicate) const = 0;
};

class FakeTrialRunner : public TrialRunner {
 public:
  explicit FakeTrialRunner(const FakeWorld& world) : world_(world) {}
  TrialResult run(const TrialRequest& request) override;
  bool senses(model::PredicateId predicate) const override { return world_.senses(predicate); }
  std::string name() const override { return "fake"; }
  std::size_t trialsRun() const { return trials_.load(); }

 private:
  const FakeWorld& world_;
  std::atomic<std::size_t> trials_{0};
};

}  // namespace btgc::ground::testing
