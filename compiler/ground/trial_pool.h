// Runs a batch of trials on `jobs` threads. Results come back in request order, so what the
// engine does with them never depends on which thread finished first; each trial's randomness
// is its request's seed. A trial that throws is a failed set-up with the exception's message.
#pragma once

#include <atomic>
#include <chrono>
#include <vector>

#include "compiler/ground/trial.h"

namespace btgc::ground {

struct TrialPoolOptions {
  unsigned jobs = 1;
  // Set from another thread (Ctrl-C): trials not yet started are skipped and come back
  // unrealized with the problem "interrupted". So are those not started by the deadline (the
  // wall-time budget: a round of trials must not run on past it).
  const std::atomic<bool>* stop = nullptr;
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

// The problem of a trial skipped for a stop or the deadline.
inline constexpr const char* kInterrupted = "interrupted";

std::vector<TrialResult> runTrials(TrialRunner& runner, const std::vector<TrialRequest>& requests,
                                   const TrialPoolOptions& options);

// A seed for trial `index` of stream `stream` under the run's seed (SplitMix64 mixing), so that
// trials are reproducible and independent of how many ran before in other streams.
std::uint64_t trialSeed(std::uint64_t run_seed, std::uint64_t stream, std::uint64_t index);
std::uint64_t hashText(const std::string& text);  // FNV-1a, for stream ids and cache keys

}  // namespace btgc::ground
