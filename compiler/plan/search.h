// Regression search over conditions (BT Expansion, Cai et al. 2021; OBTEA for the optimal order).
//
// A condition is a set of facts. Search starts at the goal; action a is relevant to condition c
// iff it adds a fact of c and deletes none, and regressing c through a gives
// c' = pre(a) ∪ (c \ add(a)): wherever c' holds, running a makes c hold. A condition is pruned
// when it holds a mutex pair or a relaxed-unreachable fact (no reachable state satisfies it), when
// it was generated before at no higher cost, or when an explored condition with no higher cost is
// a subset of it (SubsumptionIndex). Search stops at the first condition the initial state
// satisfies — for the optimal orders, once no open condition can lead to a cheaper one.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "compiler/plan/fact_set.h"
#include "compiler/plan/pod_array.h"
#include "compiler/plan/symbolic_task.h"
#include "compiler/plan/task_analysis.h"

namespace btgc::plan {

enum class SearchMode : std::uint8_t {
  Ucs,       // uniform cost: f = g. Optimal in action cost (OBTEA).
  AStar,     // f = g + h_max(c) from the initial state. Optimal, fewer expansions.
  Greedy,    // f = h_add(c), ties to the lower g. Fast, not optimal.
  Weighted,  // f = g + weight * h_add(c). Between the two.
};
const char* searchModeName(SearchMode mode);  // "ucs", "astar", "greedy", "weighted"
bool parseSearchMode(const std::string& text, SearchMode& mode);

struct SearchOptions {
  SearchMode mode = SearchMode::Ucs;
  double weight = 2.0;                  // SearchMode::Weighted
  std::size_t max_expansions = 0;       // 0: no limit
  std::size_t max_bytes = std::size_t{2} << 30;  // search memory (conditions, queue, indexes)
  bool subsumption = true;              // false only for ablation benchmarks
  std::size_t closest_kept = 5;         // frontier conditions kept for the planning context
};

struct SearchStatistics {
  std::size_t expanded = 0;
  std::size_t generated = 0;           // children that entered the open list
  std::size_t pruned_mutex = 0;        // child held a mutex pair
  std::size_t pruned_duplicate = 0;    // same condition seen before at no higher cost
  std::size_t pruned_subsumed = 0;     // an explored subset exists (at generation or at pop)
  std::size_t index_visits = 0;        // subsumption-index nodes looked at
  double seconds = 0;
  std::size_t peak_bytes = 0;
};

enum class SearchOutcome : std::uint8_t { Solved, Unsolvable, LimitReached };

struct SearchNode {
  enum class Status : std::uint8_t { Open, Expanded, Superseded, DeadEnd };  // DeadEnd: the goal
  double g = 0;                          // cost from this condition to the goal
  std::uint32_t parent = model::kNone;   // the condition this one was regressed from
  GroundActionId action = model::kNone;  // running it here achieves the parent
  Status status = Status::Open;
};

// The explored part of the search space, enough to build the tree and the planning context.
struct SearchResult {
  SearchOutcome outcome = SearchOutcome::Unsolvable;
  std::string limit;                     // which limit stopped the search, for LimitReached
  std::uint32_t solution = model::kNone; // node whose condition the initial state satisfies
  double cost = 0;
  std::vector<GroundActionId> plan;      // actions from the initial state to the goal
  std::size_t words = 0;
  PodArray<Word> conditions;             // node i's condition: words [i * words, (i + 1) * words)
  PodArray<SearchNode> nodes;            // nodes[0] is the goal
  std::vector<std::uint32_t> expanded;   // node ids in expansion order
  // Frontier conditions (generated ones) with the fewest facts the initial state lacks, best first.
  std::vector<std::uint32_t> closest;
  SearchStatistics stats;

  const Word* condition(std::uint32_t node) const { return conditions.data() + node * words; }
  std::vector<FactId> facts(std::uint32_t node) const;
};

template <std::size_t kFixedWords>
class RegressionSearch;

// Built once per task set (achiever lists, per-action bitsets) and searched once per goal.
class RegressionPlanner {
 public:
  RegressionPlanner(const SymbolicTask& task, const TaskAnalysis& analysis);
  SearchResult search(const Goal& goal, const SearchOptions& options) const;

  const SymbolicTask& task() const { return task_; }
  const TaskAnalysis& analysis() const { return analysis_; }

 private:
  template <std::size_t kFixedWords>
  friend class RegressionSearch;
  template <std::size_t kFixedWords>
  SearchResult searchWith(const Goal& goal, const SearchOptions& options) const;

  const SymbolicTask& task_;
  const TaskAnalysis& analysis_;
  std::size_t words_;
  std::vector<std::vector<GroundActionId>> achievers_;  // per fact: reachable actions adding it
  std::vector<Word> pre_bits_, add_bits_, del_bits_;     // per action
  // Per action: the facts a condition must not hold for the action to regress it: what it
  // deletes, and what is mutex with one of its preconditions (unless the action adds it).
  std::vector<Word> blocked_bits_;
  std::vector<std::uint32_t> fact_rank_;  // trie order of the subsumption index: rare facts first
  std::vector<Word> init_bits_;
  // Every action cost is a small non-negative integer: uniform-cost search can use a bucket queue.
  bool integer_costs_ = false;
};

}  // namespace btgc::plan
