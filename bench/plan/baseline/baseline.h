// The regression search and its set-trie as they were at commit 18276ad, before the speed work of
// issue 3 — frozen here so that bench/plan can run the previous code next to the
// current one in the same process (--baseline) and check that both expand the same conditions in
// the same order. Nothing outside bench/plan uses it; do not fix or extend it.
#pragma once

#include <vector>

#include "compiler/plan/search.h"

namespace btgc::plan::baseline {

class RegressionPlanner {
 public:
  RegressionPlanner(const SymbolicTask& task, const TaskAnalysis& analysis);
  SearchResult search(const Goal& goal, const SearchOptions& options) const;

 private:
  friend class RegressionSearch;
  const SymbolicTask& task_;
  const TaskAnalysis& analysis_;
  std::size_t words_;
  std::vector<std::vector<GroundActionId>> achievers_;
  std::vector<Word> pre_bits_, add_bits_, del_bits_;
  std::vector<Word> blocked_bits_;
  std::vector<std::uint32_t> fact_rank_;
  std::vector<Word> init_bits_;
};

}  // namespace btgc::plan::baseline
