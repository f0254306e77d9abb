// Frozen copy (see baseline.h). The explored conditions of a regression search, indexed for the one question the search asks
// for every new condition c: "is some explored condition s ⊆ c?" (then c is subsumed: every state
// satisfying c satisfies s, which the tree already handles). A set-trie (Hoffmann & Koehler's
// UBTree) over the facts of each set in increasing order answers it by walking only the branches
// whose facts are all in c, instead of scanning every explored condition.
//
// Each set carries its cost-to-goal g, and a query asks for a subset with g <= bound, so that
// orders other than uniform cost (A*, where an explored condition may have a higher g) stay
// optimal.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "compiler/plan/fact_set.h"

namespace btgc::plan::baseline {

class SubsumptionIndex {
 public:
  // `rank`: the order in which facts are laid along trie paths (rank[f] < rank[g]: f first).
  // Rare facts first keeps queries cheap: a query skips at once every branch that starts with a
  // fact it lacks. Empty: fact id order.
  explicit SubsumptionIndex(std::vector<std::uint32_t> rank = {});

  // Inserting a set again keeps the smaller g.
  void insert(std::vector<FactId> facts, double g);
  // Whether a stored set S with S ⊆ query and g(S) <= bound exists.
  bool containsSubsetOf(const Word* query, double bound = kAnyCost) const;

  std::size_t sets() const { return sets_; }
  std::size_t nodes() const { return nodes_.size(); }
  std::size_t bytes() const { return nodes_.capacity() * sizeof(Node); }
  std::size_t visited() const { return visited_; }  // trie nodes looked at by all queries

  static constexpr double kAnyCost = std::numeric_limits<double>::infinity();

 private:
  static constexpr std::uint32_t kNil = ~std::uint32_t{0};
  struct Node {
    FactId fact = 0;
    std::uint32_t first_child = kNil;
    std::uint32_t next_sibling = kNil;
    bool ends = false;  // a stored set ends here
    double end_g = std::numeric_limits<double>::infinity();  // its g
    double min_g = std::numeric_limits<double>::infinity();  // smallest end_g in the subtree
  };
  std::vector<std::uint32_t> rank_;
  std::vector<Node> nodes_;  // nodes_[0] is the root (the empty prefix)
  std::size_t sets_ = 0;
  mutable std::vector<std::uint32_t> stack_;
  mutable std::size_t visited_ = 0;
};

}  // namespace btgc::plan::baseline
