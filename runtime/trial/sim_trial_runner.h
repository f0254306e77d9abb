// The simulation-backed TrialRunner: every trial builds its own Simbody world from the task
// set's scene, sets the start state up with the realizers of runtime/sense (choosing the atoms
// the request leaves open at random: free objects stacked, set on fixtures or put in a free
// hand), runs the policy template with runtime/arm's PolicyRunner, lets the world settle and
// senses every atom of every sensable predicate. The robot models are loaded once and shared;
// everything else is per trial, so trials run in parallel.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "compiler/base/file_system.h"
#include "compiler/diagnostics/diagnostics.h"
#include "compiler/ground/trial.h"
#include "compiler/model/domain.h"

namespace btgc::trial {

struct SimTrialOptions {
  double settle_before = 0.3;   // s of world time after the set-up
  double settle_after = 0.5;    // s after the policy, before the end state is sensed
  double policy_timeout = 40;   // s of world time one policy run may take
  int set_up_attempts = 3;      // random arrangements tried before the bare request
  // s between the senses taken while a policy runs: `btgc run`'s default tick (runtime/bt
  // RunOptions::tick_period), so a trial sees the intermediate states a tree would.
  double watch_period = 0.05;
};

class SimTrialRunner : public ground::TrialRunner {
 public:
  // Loads the robots of every task set's scene through `fs`; null after reporting diagnostics
  // (E06x) when a scene cannot be simulated. `domain` must outlive the runner.
  static std::unique_ptr<SimTrialRunner> create(const model::Domain& domain, const FileSystem& fs,
                                                SourceMap& sources, DiagnosticSink& diagnostics,
                                                SimTrialOptions options = {});
  ~SimTrialRunner() override;

  ground::TrialResult run(const ground::TrialRequest& request) override;
  bool senses(model::PredicateId predicate) const override;
  std::string name() const override { return "simbody"; }

  struct Impl;

 private:
  explicit SimTrialRunner(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace btgc::trial
