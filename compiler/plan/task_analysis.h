// What the planner knows about a SymbolicTask before it searches, computed once per task set and
// shared by all its goals (they share the initial state):
// - relaxed reachability and the h_add / h_max cost of every fact from the initial state;
// - h² mutexes: pairs of facts that no state reachable from the initial state makes true
//   together (Holding(r, x) with HandEmpty(r); On(x, a) with On(x, b)). Inferred from the task,
//   never listed by hand; a regressed condition holding such a pair describes no reachable state
//   and is pruned.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "compiler/plan/fact_set.h"
#include "compiler/plan/symbolic_task.h"

namespace btgc::plan {

inline constexpr double kUnreachable = std::numeric_limits<double>::infinity();

struct AnalysisOptions {
  bool h2_mutexes = true;  // false: only relaxed reachability and complement pairs (benchmarks)
};

struct TaskAnalysis {
  std::size_t words = 0;             // bitset width of a fact set, in words
  std::vector<double> h_add, h_max;  // per fact; kUnreachable when relaxed-unreachable
  // Row f: the facts g such that {f, g} may hold together in a reachable state (f itself iff f
  // is reachable). numFacts() rows of `words` words.
  std::vector<Word> compatible;
  std::vector<bool> action_reachable;  // every pair of its precondition is compatible
  std::size_t mutex_pairs = 0;         // unordered pairs of reachable facts that are mutex
  std::size_t h2_sweeps = 0;

  const Word* row(FactId f) const { return compatible.data() + f * words; }
  bool reachable(FactId f) const { return bits::test(row(f), f); }
  bool mutex(FactId a, FactId b) const { return !bits::test(row(a), b); }
  // Whether every pair of facts in `set` is compatible (so some reachable state may satisfy it).
  bool consistent(const Word* set) const;
};

TaskAnalysis Analyze(const SymbolicTask& task, const AnalysisOptions& options = {});

}  // namespace btgc::plan
