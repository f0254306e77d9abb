// The explored conditions of a regression search, indexed for the one question the search asks
// for every condition it pops: "is some explored condition s ⊆ c?" (then c is subsumed: every
// state satisfying c satisfies s, which the tree already handles). A set-trie (Hoffmann &
// Koehler's UBTree) over the facts of each set answers it by walking only the branches whose
// facts are all in c, instead of scanning every explored condition.
//
// Each set can carry its cost-to-goal g, and a query asks for a subset with g <= bound, so that
// orders other than uniform cost (A*, where an explored condition may have a higher g) stay
// optimal. Uniform-cost order needs no costs: it pops conditions by nondecreasing g, so every
// stored set qualifies; an index built without costs answers a query whose bound is below a
// stored g with "no" (less pruning, never a wrong one).
//
// The layout is for the cache: a node lives in its parent's run of edges, so walking a path
// touches one run per level, and a fresh set's tail is appended in one place.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "compiler/plan/fact_set.h"
#include "compiler/plan/pod_array.h"

namespace btgc::plan {

class SubsumptionIndex {
 public:
  // `rank`: the order in which facts are laid along trie paths (rank[f] < rank[g]: f first;
  // equal ranks by fact id). A query skips at once every branch that starts with a fact it
  // lacks, so facts that few conditions hold should come first. Empty: fact id order.
  // `costs`: keep each set's g (see above).
  explicit SubsumptionIndex(std::vector<std::uint32_t> rank = {}, bool costs = true);

  // Inserting a set again keeps the smaller g.
  void insert(const std::vector<FactId>& facts, double g);
  void insert(const Word* set, std::size_t words, double g);
  // Whether a stored set S with S ⊆ query and g(S) <= bound exists.
  bool containsSubsetOf(const Word* query, double bound = kAnyCost) const;

  std::size_t sets() const { return sets_; }
  std::size_t nodes() const { return nodes_; }
  std::size_t bytes() const {
    return edges_.capacity() * sizeof(Edge) + (position_.capacity() + order_.capacity()) * 4;
  }
  std::size_t visited() const { return visited_; }  // trie edges looked at by all queries

  static constexpr double kAnyCost = std::numeric_limits<double>::infinity();

 private:
  static constexpr std::uint32_t kEnds = std::uint32_t{1} << 31;  // in Edge::fact
  // An edge is the node it leads to: its fact, and its own run of child edges
  // edges_[first, first + count), whose capacity is count rounded up to a power of two.
  // Costs are floats rounded towards "prune less" (min_g down, end_g up): exact for integer
  // costs, and never a wrong answer for others.
  struct Edge {
    std::uint32_t fact;  // | kEnds when a stored set ends here
    std::uint32_t first;
    std::uint32_t count;
    float min_g;  // the smallest g of a set in the subtree
    float end_g;  // the g of the set ending here (infinity: none)
  };
  struct Run {
    std::uint32_t first, count;
  };
  void insertPath(double g);  // the facts in path_, in trie order
  // Appends an edge for `fact` to the run (first, count), moving the run when it is full.
  void append(std::uint32_t& first, std::uint32_t& count, FactId fact);
  bool walk(const Word* query) const;
  bool walkBounded(const Word* query, double bound) const;

  // Trie order: position_[f] is f's place along paths, order_[p] the fact at place p. A set is
  // put in order by setting its positions in a bitset and reading them back ascending.
  std::vector<std::uint32_t> position_, order_;
  bool costs_kept_;
  PodArray<Edge> edges_;
  Run root_{0, 0};
  std::vector<std::vector<std::uint32_t>> free_runs_;  // by log2 of the capacity
  float root_min_g_ = std::numeric_limits<float>::infinity();
  float root_end_g_ = std::numeric_limits<float>::infinity();
  double max_g_ = -std::numeric_limits<double>::infinity();  // largest g stored
  bool empty_stored_ = false;  // the empty set (the root) is stored
  std::size_t sets_ = 0, nodes_ = 1;
  std::vector<Word> positions_;      // insert scratch: the set as positions
  std::vector<std::uint32_t> path_;  // insert scratch: the set in trie order
  mutable std::vector<Run> stack_;
  mutable std::size_t visited_ = 0;
};

}  // namespace btgc::plan
