#include "compiler/ground/trial_pool.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <thread>

namespace btgc::ground {

namespace {

TrialResult runOne(TrialRunner& runner, const TrialRequest& request,
                   const TrialPoolOptions& options) {
  TrialResult result;
  if ((options.stop && options.stop->load()) || std::chrono::steady_clock::now() > options.deadline) {
    result.problems.push_back(kInterrupted);
    return result;
  }
  auto start = std::chrono::steady_clock::now();
  try {
    result = runner.run(request);
  } catch (const std::exception& e) {
    result = TrialResult{};
    result.problems.push_back(std::string("the trial runner failed: ") + e.what());
  }
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace

std::vector<TrialResult> runTrials(TrialRunner& runner, const std::vector<TrialRequest>& requests,
                                   const TrialPoolOptions& options) {
  std::vector<TrialResult> results(requests.size());
  unsigned jobs = std::max(1u, std::min<unsigned>(options.jobs,
                                                  static_cast<unsigned>(requests.size())));
  if (jobs <= 1) {
    for (std::size_t i = 0; i < requests.size(); ++i)
      results[i] = runOne(runner, requests[i], options);
    return results;
  }
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> workers;
  for (unsigned j = 0; j < jobs; ++j)
    workers.emplace_back([&] {
      for (std::size_t i = next++; i < requests.size(); i = next++)
        results[i] = runOne(runner, requests[i], options);
    });
  for (std::thread& t : workers) t.join();
  return results;
}

std::uint64_t trialSeed(std::uint64_t run_seed, std::uint64_t stream, std::uint64_t index) {
  auto mix = [](std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  };
  return mix(mix(mix(run_seed) ^ stream) ^ index);
}

std::uint64_t hashText(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : text) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

}  // namespace btgc::ground
