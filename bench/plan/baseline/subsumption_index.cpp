#include "bench/plan/baseline/subsumption_index.h"

#include <algorithm>

namespace btgc::plan::baseline {

SubsumptionIndex::SubsumptionIndex(std::vector<std::uint32_t> rank) : rank_(std::move(rank)) {
  nodes_.emplace_back();
}

void SubsumptionIndex::insert(std::vector<FactId> facts, double g) {
  if (!rank_.empty())
    std::sort(facts.begin(), facts.end(), [&](FactId a, FactId b) {
      return rank_[a] != rank_[b] ? rank_[a] < rank_[b] : a < b;
    });
  else
    std::sort(facts.begin(), facts.end());
  std::uint32_t node = 0;
  nodes_[0].min_g = std::min(nodes_[0].min_g, g);
  for (FactId f : facts) {
    std::uint32_t child = nodes_[node].first_child;
    while (child != kNil && nodes_[child].fact != f) child = nodes_[child].next_sibling;
    if (child == kNil) {
      child = static_cast<std::uint32_t>(nodes_.size());
      Node fresh;
      fresh.fact = f;
      fresh.next_sibling = nodes_[node].first_child;
      nodes_.push_back(fresh);
      nodes_[node].first_child = child;
    }
    node = child;
    nodes_[node].min_g = std::min(nodes_[node].min_g, g);
  }
  if (!nodes_[node].ends) ++sets_;
  nodes_[node].ends = true;
  nodes_[node].end_g = std::min(nodes_[node].end_g, g);
}

bool SubsumptionIndex::containsSubsetOf(const Word* query, double bound) const {
  if (sets_ == 0 || nodes_[0].min_g > bound) return false;
  if (nodes_[0].ends && nodes_[0].end_g <= bound) return true;  // the empty set is stored
  stack_.clear();
  stack_.push_back(0);
  while (!stack_.empty()) {
    std::uint32_t node = stack_.back();
    stack_.pop_back();
    for (std::uint32_t child = nodes_[node].first_child; child != kNil;
         child = nodes_[child].next_sibling) {
      const Node& c = nodes_[child];
      ++visited_;
      if (c.min_g > bound || !bits::test(query, c.fact)) continue;
      if (c.ends && c.end_g <= bound) return true;
      if (c.first_child != kNil) stack_.push_back(child);
    }
  }
  return false;
}

}  // namespace btgc::plan::baseline
