#include "compiler/plan/task_analysis.h"

#include <algorithm>
#include <functional>
#include <queue>

namespace btgc::plan {

namespace {

// Relaxed cost of every fact from the initial state (Knuth's generalisation of Dijkstra: the
// cost of an action is final once its last precondition is, because sum and max are superior
// functions). `additive`: h_add, else h_max.
std::vector<double> relaxedCosts(const SymbolicTask& task,
                                 const std::vector<std::vector<GroundActionId>>& pre_of,
                                 bool additive) {
  const std::size_t n = task.numFacts();
  std::vector<double> cost(n, kUnreachable);
  std::vector<bool> done(n, false);
  std::vector<std::uint32_t> remaining(task.actions.size());
  std::vector<double> accumulated(task.actions.size(), 0.0);
  using Entry = std::pair<double, FactId>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  auto relax = [&](FactId f, double c) {
    if (c < cost[f]) {
      cost[f] = c;
      queue.push({c, f});
    }
  };
  auto fire = [&](GroundActionId a) {
    double c = accumulated[a] + task.actions[a].cost;
    for (FactId f : task.actions[a].add) relax(f, c);
  };
  for (GroundActionId a = 0; a < task.actions.size(); ++a) {
    remaining[a] = static_cast<std::uint32_t>(task.actions[a].pre.size());
    if (remaining[a] == 0) fire(a);
  }
  for (FactId f : task.init) relax(f, 0.0);
  while (!queue.empty()) {
    auto [c, f] = queue.top();
    queue.pop();
    if (done[f] || c > cost[f]) continue;
    done[f] = true;
    for (GroundActionId a : pre_of[f]) {
      accumulated[a] = additive ? accumulated[a] + c : std::max(accumulated[a], c);
      if (--remaining[a] == 0) fire(a);
    }
  }
  return cost;
}

}  // namespace

bool TaskAnalysis::consistent(const Word* set) const {
  bool ok = true;
  bits::forEach(set, words, [&](FactId f) {
    if (ok && !bits::isSubset(set, row(f), words)) ok = false;
  });
  return ok;
}

TaskAnalysis Analyze(const SymbolicTask& task, const AnalysisOptions& options) {
  TaskAnalysis result;
  const std::size_t n = task.numFacts();
  const std::size_t w = result.words = std::max<std::size_t>(1, bits::wordsFor(n));
  std::vector<std::vector<GroundActionId>> pre_of(n);
  for (GroundActionId a = 0; a < task.actions.size(); ++a)
    for (FactId f : task.actions[a].pre) pre_of[f].push_back(a);
  result.h_add = relaxedCosts(task, pre_of, true);
  result.h_max = relaxedCosts(task, pre_of, false);

  // Per-action fact sets as bitsets, for the sweeps below.
  const std::size_t num_actions = task.actions.size();
  std::vector<Word> pre_bits(num_actions * w, 0), add_bits(num_actions * w, 0),
      del_bits(num_actions * w, 0);
  for (GroundActionId a = 0; a < num_actions; ++a) {
    for (FactId f : task.actions[a].pre) bits::set(&pre_bits[a * w], f);
    for (FactId f : task.actions[a].add) bits::set(&add_bits[a * w], f);
    for (FactId f : task.actions[a].del) bits::set(&del_bits[a * w], f);
  }

  std::vector<Word>& rows = result.compatible;
  rows.assign(n * w, 0);
  result.action_reachable.assign(num_actions, false);

  if (!options.h2_mutexes) {
    // Relaxed reachability only: every pair of reachable facts is compatible, except an atom
    // and its own complement.
    std::vector<Word> reachable(w, 0);
    for (FactId f = 0; f < n; ++f)
      if (result.h_max[f] != kUnreachable) bits::set(reachable.data(), f);
    for (FactId f = 0; f < n; ++f) {
      if (!bits::test(reachable.data(), f)) continue;
      std::copy(reachable.begin(), reachable.end(), rows.begin() + f * w);
      if (task.facts[f].complement != model::kNone)
        bits::reset(&rows[f * w], task.facts[f].complement);
    }
    for (GroundActionId a = 0; a < num_actions; ++a)
      result.action_reachable[a] = bits::isSubset(&pre_bits[a * w], reachable.data(), w);
  } else {
    // h²: the least set of fact pairs closed under "an action applicable in h² adds p, and q is
    // added too or is compatible with every precondition and not deleted". Rows only grow, so
    // sweeps repeat until nothing changes; rows are made symmetric after each sweep.
    for (FactId p : task.init)
      for (FactId q : task.init) bits::set(&rows[p * w], q);
    std::vector<Word> with_all_pre(w), diagonal(w);
    bool changed = true;
    while (changed) {
      changed = false;
      ++result.h2_sweeps;
      std::fill(diagonal.begin(), diagonal.end(), 0);
      for (FactId f = 0; f < n; ++f)
        if (bits::test(&rows[f * w], f)) bits::set(diagonal.data(), f);
      for (GroundActionId a = 0; a < num_actions; ++a) {
        const GroundAction& action = task.actions[a];
        const Word* pre = &pre_bits[a * w];
        bool applicable = true;
        for (FactId p : action.pre)
          if (!bits::isSubset(pre, &rows[p * w], w)) {
            applicable = false;
            break;
          }
        if (!applicable) continue;
        result.action_reachable[a] = true;
        std::copy(diagonal.begin(), diagonal.end(), with_all_pre.begin());
        for (FactId p : action.pre)
          for (std::size_t i = 0; i < w; ++i) with_all_pre[i] &= rows[p * w + i];
        const Word* del = &del_bits[a * w];
        const Word* add = &add_bits[a * w];
        for (std::size_t i = 0; i < w; ++i) with_all_pre[i] = (with_all_pre[i] & ~del[i]) | add[i];
        for (FactId p : action.add) {
          Word* row = &rows[p * w];
          for (std::size_t i = 0; i < w; ++i) {
            Word grown = row[i] | with_all_pre[i];
            if (grown != row[i]) {
              row[i] = grown;
              changed = true;
            }
          }
        }
      }
      for (FactId p = 0; p < n; ++p)
        bits::forEach(&rows[p * w], w, [&](FactId q) {
          if (!bits::test(&rows[q * w], p)) {
            bits::set(&rows[q * w], p);
            changed = true;
          }
        });
    }
  }

  for (FactId p = 0; p < n; ++p) {
    if (!result.reachable(p)) continue;
    for (FactId q = p + 1; q < n; ++q)
      if (result.reachable(q) && result.mutex(p, q)) ++result.mutex_pairs;
  }
  return result;
}

}  // namespace btgc::plan
