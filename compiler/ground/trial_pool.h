// Runs a batch of trials on `jobs` threads. Results come back in request order, so what the
// engine does with them never depends on which thread finished first; each trial's randomness
// is its request's seed. A trial that throws is a failed set-up with the exception's message.
#pragma once

#include <atomic>
#include <vector>

#include "compiler/ground/trial.h"

namespace btgc::ground {

struct TrialPoolOptions {
  unsigned jobs = 1;
  // Set from another thread (Ctrl-C, a budget): trials not yet started are skipped and come back
  // unrealized with the problem "interrupted".
  const std::atomic<bool>* stop = nullptr;
};

std::vector<TrialResult> runTrials(TrialRunner& runner, const std::vector<TrialRequest>& requests,
                                   const TrialPoolOptions& options);

// A seed for trial `index` of stream `stream` under the run's seed (SplitMix64 mixing), so that
// trials are reproducible and independent of how many ran before in other streams.
std::uint64_t trialSeed(std::uint64_t run_seed, std::uint64_t stream, std::uint64_t index);
std::uint64_t hashText(const std::string& text);  // FNV-1a, for stream ids and cache keys

}  // namespace btgc::ground
