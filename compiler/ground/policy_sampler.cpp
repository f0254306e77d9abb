#include "compiler/ground/policy_sampler.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace btgc::ground {

double trialScore(bool consistent, bool policy_ran, double numeric_error) {
  if (consistent) return 1.0;
  // A miss by a few millimetres is better than one by a decimetre; a run that went through is
  // better than one that stopped.
  double miss = std::min(1.0, std::max(0.0, numeric_error)) * 0.5;
  return (policy_ran ? 0.0 : -1.0) - miss;
}

PolicySampler::PolicySampler(const model::Domain& domain, SamplerOptions options)
    : domain_(domain), options_(options) {}

std::vector<double> PolicySampler::defaults(model::PolicyId policy) const {
  std::vector<double> out;
  for (const model::HyperParam& h : domain_.policies.at(policy).hyperparams)
    out.push_back(h.default_value);
  return out;
}

PolicySampler::Search& PolicySampler::searchFor(std::uint32_t schema, model::PolicyId policy) {
  auto [it, inserted] = searches_.try_emplace({schema, policy});
  Search& s = it->second;
  if (inserted) {
    for (const model::HyperParam& h : domain_.policies.at(policy).hyperparams) {
      double lo = h.range ? h.range->first : h.default_value;
      double hi = h.range ? h.range->second : h.default_value;
      s.mean.push_back(h.default_value);
      s.sigma.push_back((hi - lo) / 4);
      std::vector<double> w;
      for (double c : h.choices) w.push_back(c == h.default_value ? 2.0 : 1.0);
      s.weights.push_back(std::move(w));
    }
  }
  return s;
}

std::vector<double> PolicySampler::sample(std::uint32_t schema, model::PolicyId policy,
                                          std::mt19937_64& rng) {
  Search& s = searchFor(schema, policy);
  const auto& params = domain_.policies.at(policy).hyperparams;
  std::vector<double> theta;
  if (options_.use_execution_contexts && !s.drew_default) {
    s.drew_default = true;
    return defaults(policy);
  }
  for (std::size_t i = 0; i < params.size(); ++i) {
    const model::HyperParam& h = params[i];
    if (!h.choices.empty()) {
      std::vector<double> w = s.weights[i];
      if (!options_.use_execution_contexts) std::fill(w.begin(), w.end(), 1.0);
      std::discrete_distribution<std::size_t> pick(w.begin(), w.end());
      theta.push_back(h.choices[pick(rng)]);
    } else if (h.range) {
      double lo = h.range->first, hi = h.range->second;
      double v;
      if (!options_.use_execution_contexts) {
        v = std::uniform_real_distribution<double>(lo, hi)(rng);
      } else {
        v = std::normal_distribution<double>(s.mean[i], std::max(s.sigma[i], 1e-9))(rng);
      }
      theta.push_back(std::clamp(v, lo, hi));
    } else {
      theta.push_back(h.default_value);
    }
  }
  return theta;
}

void PolicySampler::feedback(std::uint32_t schema, model::PolicyId policy,
                             const std::vector<double>& theta, double score) {
  Search& s = searchFor(schema, policy);
  s.history.push_back({theta, score});
  if (options_.use_execution_contexts) refit(policy, s);
}

void PolicySampler::refit(model::PolicyId policy, Search& s) {
  const auto& params = domain_.policies.at(policy).hyperparams;
  std::vector<std::size_t> order(s.history.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return s.history[a].second > s.history[b].second;
  });
  std::size_t elites = std::max(options_.min_elites,
                                static_cast<std::size_t>(std::ceil(options_.elite_fraction *
                                                                   order.size())));
  elites = std::min(elites, order.size());
  for (std::size_t i = 0; i < params.size(); ++i) {
    const model::HyperParam& h = params[i];
    if (!h.choices.empty()) {
      std::vector<double> w(h.choices.size(), 0.5);  // smoothing keeps every choice possible
      for (std::size_t e = 0; e < elites; ++e) {
        double v = s.history[order[e]].first.at(i);
        for (std::size_t c = 0; c < h.choices.size(); ++c)
          if (h.choices[c] == v) w[c] += 1.0;
      }
      s.weights[i] = w;
    } else if (h.range) {
      double lo = h.range->first, hi = h.range->second;
      double mean = 0;
      for (std::size_t e = 0; e < elites; ++e) mean += s.history[order[e]].first.at(i);
      mean /= static_cast<double>(elites);
      double var = 0;
      for (std::size_t e = 0; e < elites; ++e) {
        double d = s.history[order[e]].first.at(i) - mean;
        var += d * d;
      }
      var /= static_cast<double>(elites);
      // Until the elites agree on success, keep exploring at a quarter of the range.
      bool all_good = s.history[order[elites - 1]].second >= 1.0;
      double floor = all_good ? (hi - lo) / 20 : (hi - lo) / 4;
      s.mean[i] = mean;
      s.sigma[i] = std::max(std::sqrt(var), floor);
    }
  }
}

std::vector<double> PolicySampler::incumbent(std::uint32_t schema, model::PolicyId policy) const {
  auto it = searches_.find({schema, policy});
  if (it == searches_.end() || it->second.history.empty()) return defaults(policy);
  const auto& h = it->second.history;
  std::size_t best = 0;
  for (std::size_t i = 1; i < h.size(); ++i)
    if (h[i].second > h[best].second) best = i;
  return h[best].first;
}

void PolicySampler::inherit(std::uint32_t from, std::uint32_t to) {
  std::vector<std::pair<model::PolicyId, Search>> copies;
  for (const auto& [key, search] : searches_)
    if (key.first == from) copies.emplace_back(key.second, search);
  for (auto& [policy, search] : copies) searches_[{to, policy}] = std::move(search);
}

std::size_t PolicySampler::evaluations(std::uint32_t schema, model::PolicyId policy) const {
  auto it = searches_.find({schema, policy});
  return it == searches_.end() ? 0 : it->second.history.size();
}

std::string PolicySampler::describe(model::PolicyId policy, const std::vector<double>& theta) const {
  const auto& params = domain_.policies.at(policy).hyperparams;
  std::string out;
  for (std::size_t i = 0; i < params.size() && i < theta.size(); ++i)
    out += (i ? ", " : "") + domain_.nameOf(params[i].name) + "=" +
           model::formatQuantity(theta[i], params[i].kind);
  return out;
}

}  // namespace btgc::ground
