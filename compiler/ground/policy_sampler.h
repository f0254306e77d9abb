// Hyperparameter search for policy templates, with the execution contexts as feedback: a
// cross-entropy method per (schema, template). Each trial's score says how it went (consistent,
// ran but wrong, failed, and by how much it missed); the sampling distribution is refitted to
// the best trials so far. The first draw is the template's defaults (what its author expects to
// work). With use_execution_contexts = false the sampler is blind: every draw is uniform over
// the declared ranges and choices, and feedback is ignored (the paper's "w/o contexts").
#pragma once

#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "compiler/model/domain.h"

namespace btgc::ground {

struct SamplerOptions {
  bool use_execution_contexts = true;
  double elite_fraction = 0.3;
  std::size_t min_elites = 2;
};

// How a trial went, for the search: higher is better.
double trialScore(bool consistent, bool policy_ran, double numeric_error);

class PolicySampler {
 public:
  PolicySampler(const model::Domain& domain, SamplerOptions options);

  std::vector<double> sample(std::uint32_t schema, model::PolicyId policy, std::mt19937_64& rng);
  void feedback(std::uint32_t schema, model::PolicyId policy, const std::vector<double>& theta,
                double score);
  // The best hyperparameters tried so far (the defaults before any feedback).
  std::vector<double> incumbent(std::uint32_t schema, model::PolicyId policy) const;
  std::size_t evaluations(std::uint32_t schema, model::PolicyId policy) const;
  // A copy of a schema (a variant, a narrower type) runs the same policies: it starts its search
  // where the original's is, not from the defaults.
  void inherit(std::uint32_t from, std::uint32_t to);

  // "approach=0.1m, yaw=0rad".
  std::string describe(model::PolicyId policy, const std::vector<double>& theta) const;

 private:
  struct Search {
    std::vector<std::pair<std::vector<double>, double>> history;  // θ, score
    std::vector<double> mean, sigma;                              // continuous parameters
    std::vector<std::vector<double>> weights;                     // choice parameters
    bool drew_default = false;
  };
  Search& searchFor(std::uint32_t schema, model::PolicyId policy);
  void refit(model::PolicyId policy, Search& search);
  std::vector<double> defaults(model::PolicyId policy) const;

  const model::Domain& domain_;
  SamplerOptions options_;
  std::map<std::pair<std::uint32_t, model::PolicyId>, Search> searches_;
};

}  // namespace btgc::ground
