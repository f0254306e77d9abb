#include "compiler/plan/subsumption_index.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace btgc::plan {

namespace {

// (Costs beyond the float range saturate: converting them would be undefined.)
float roundedDown(double x) {
  if (x >= std::numeric_limits<float>::max()) return std::numeric_limits<float>::max();
  if (x < -std::numeric_limits<float>::max()) return -std::numeric_limits<float>::infinity();
  auto f = static_cast<float>(x);
  return f > x ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}
float roundedUp(double x) {
  if (x > std::numeric_limits<float>::max()) return std::numeric_limits<float>::infinity();
  if (x <= -std::numeric_limits<float>::max()) return -std::numeric_limits<float>::max();
  auto f = static_cast<float>(x);
  return f < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

constexpr float kNoCost = std::numeric_limits<float>::infinity();

}  // namespace

SubsumptionIndex::SubsumptionIndex(std::vector<std::uint32_t> rank, bool costs)
    : costs_kept_(costs) {
  order_.resize(rank.size());
  std::iota(order_.begin(), order_.end(), 0);
  std::stable_sort(order_.begin(), order_.end(),
                   [&](FactId a, FactId b) { return rank[a] < rank[b]; });
  position_.resize(rank.size());
  for (std::uint32_t p = 0; p < order_.size(); ++p) position_[order_[p]] = p;
}

void SubsumptionIndex::insert(const std::vector<FactId>& facts, double g) {
  std::size_t bound = position_.size();
  for (FactId f : facts) bound = std::max<std::size_t>(bound, f + 1);
  std::vector<Word> set(bits::wordsFor(bound), 0);
  for (FactId f : facts) bits::set(set.data(), f);
  insert(set.data(), set.size(), g);
}

void SubsumptionIndex::insert(const Word* set, std::size_t words, double g) {
  path_.clear();
  if (order_.empty()) {  // fact id order
    bits::forEach(set, words, [&](FactId f) { path_.push_back(f); });
  } else {
    positions_.assign(words, 0);
    bits::forEach(set, words, [&](FactId f) { bits::set(positions_.data(), position_[f]); });
    bits::forEach(positions_.data(), words, [&](FactId p) { path_.push_back(order_[p]); });
  }
  insertPath(g);
}

void SubsumptionIndex::append(std::uint32_t& first, std::uint32_t& count, FactId fact) {
  std::uint32_t capacity = count <= 1 ? count : std::uint32_t{1} << (32 - __builtin_clz(count - 1));
  if (count == capacity) {  // full: move to a run twice as large
    std::uint32_t grown = capacity ? 2 * capacity : 1;
    auto size_class = static_cast<std::size_t>(__builtin_ctz(grown));
    if (free_runs_.size() <= size_class) free_runs_.resize(size_class + 1);
    std::uint32_t at;
    if (!free_runs_[size_class].empty()) {
      at = free_runs_[size_class].back();
      free_runs_[size_class].pop_back();
    } else {
      at = static_cast<std::uint32_t>(edges_.size());
      edges_.resize(edges_.size() + grown);
    }
    std::copy(edges_.begin() + first, edges_.begin() + first + count, edges_.begin() + at);
    if (capacity) free_runs_[static_cast<std::size_t>(__builtin_ctz(capacity))].push_back(first);
    first = at;
  }
  edges_[first + count++] = {fact, 0, 0, kNoCost, kNoCost};
  ++nodes_;
}

void SubsumptionIndex::insertPath(double g) {
  max_g_ = std::max(max_g_, g);
  const float down = roundedDown(g), up = roundedUp(g);
  if (costs_kept_) root_min_g_ = std::min(root_min_g_, down);
  constexpr std::uint32_t kRoot = ~std::uint32_t{0};
  std::uint32_t at = kRoot;  // the edge of the current node (an index: append moves edges_)
  std::size_t depth = 0;
  // Down the existing prefix.
  for (; depth < path_.size(); ++depth) {
    Run run = at == kRoot ? root_ : Run{edges_[at].first, edges_[at].count};
    std::uint32_t e = run.first, end = run.first + run.count;
    while (e != end && (edges_[e].fact & ~kEnds) != path_[depth]) ++e;
    if (e == end) break;
    at = e;
    if (costs_kept_) edges_[at].min_g = std::min(edges_[at].min_g, down);
  }
  if (depth < path_.size()) {
    // The first new node joins a run; the rest is a chain, laid out in one piece.
    if (at == kRoot) {
      append(root_.first, root_.count, path_[depth]);
      at = root_.first + root_.count - 1;
    } else {
      std::uint32_t first = edges_[at].first, count = edges_[at].count;
      append(first, count, path_[depth]);
      edges_[at].first = first;
      edges_[at].count = count;
      at = first + count - 1;
    }
    if (costs_kept_) edges_[at].min_g = down;
    std::size_t tail = path_.size() - depth - 1;
    auto next = static_cast<std::uint32_t>(edges_.size());
    edges_.resize(edges_.size() + tail);
    for (std::size_t d = depth + 1; d < path_.size(); ++d, ++next) {
      edges_[at].first = next;
      edges_[at].count = 1;
      edges_[next] = {path_[d], 0, 0, costs_kept_ ? down : kNoCost, kNoCost};
      at = next;
    }
    nodes_ += tail;
  }
  bool stored = at == kRoot ? empty_stored_ : (edges_[at].fact & kEnds) != 0;
  if (!stored) ++sets_;
  if (at == kRoot) {
    empty_stored_ = true;
    if (costs_kept_) root_end_g_ = std::min(root_end_g_, up);
  } else {
    edges_[at].fact |= kEnds;
    if (costs_kept_) edges_[at].end_g = std::min(edges_[at].end_g, up);
  }
}

bool SubsumptionIndex::containsSubsetOf(const Word* query, double bound) const {
  if (sets_ == 0) return false;
  if (bound >= max_g_) return empty_stored_ || walk(query);
  if (!costs_kept_ || root_min_g_ > bound) return false;
  if (empty_stored_ && root_end_g_ <= bound) return true;
  return walkBounded(query, bound);
}

// Every stored set qualifies by cost: only the facts matter. A run is tested 64 edges at a time
// without branches (which edges' facts the query holds, as a mask), then only its matches are
// followed: most edges miss, and a branch per edge would be mispredicted half the time.
bool SubsumptionIndex::walk(const Word* query) const {
  stack_.clear();
  stack_.push_back(root_);
  std::size_t visited = 0;
  while (!stack_.empty()) {
    Run run = stack_.back();
    stack_.pop_back();
    visited += run.count;
    for (std::uint32_t base = 0; base < run.count; base += 64) {
      const Edge* e = edges_.data() + run.first + base;
      const std::uint32_t n = std::min<std::uint32_t>(64, run.count - base);
      std::uint64_t hits = 0;
      for (std::uint32_t i = 0; i < n; ++i) {
        FactId f = e[i].fact & ~kEnds;
        hits |= ((query[f >> 6] >> (f & 63)) & 1) << i;
      }
      for (; hits; hits &= hits - 1) {
        const Edge& hit = e[__builtin_ctzll(hits)];
        if (hit.fact & kEnds) {
          visited_ += visited;
          return true;
        }
        stack_.push_back({hit.first, hit.count});
      }
    }
  }
  visited_ += visited;
  return false;
}

bool SubsumptionIndex::walkBounded(const Word* query, double bound) const {
  stack_.clear();
  stack_.push_back(root_);
  while (!stack_.empty()) {
    Run run = stack_.back();
    stack_.pop_back();
    const Edge* e = edges_.data() + run.first;
    for (const Edge* end = e + run.count; e != end; ++e) {
      ++visited_;
      if (e->min_g > bound || !bits::test(query, e->fact & ~kEnds)) continue;
      if ((e->fact & kEnds) && e->end_g <= bound) return true;
      if (e->count) stack_.push_back({e->first, e->count});
    }
  }
  return false;
}

}  // namespace btgc::plan
