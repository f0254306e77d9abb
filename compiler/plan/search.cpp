#include "compiler/plan/search.h"

#include <algorithm>
#include <chrono>
#include <functional>

#include "compiler/plan/subsumption_index.h"

namespace btgc::plan {

const char* searchModeName(SearchMode mode) {
  switch (mode) {
    case SearchMode::Ucs: return "ucs";
    case SearchMode::AStar: return "astar";
    case SearchMode::Greedy: return "greedy";
    case SearchMode::Weighted: return "weighted";
  }
  return "?";
}

bool parseSearchMode(const std::string& text, SearchMode& mode) {
  for (SearchMode m : {SearchMode::Ucs, SearchMode::AStar, SearchMode::Greedy, SearchMode::Weighted})
    if (text == searchModeName(m)) {
      mode = m;
      return true;
    }
  return false;
}

std::vector<FactId> SearchResult::facts(std::uint32_t node) const {
  std::vector<FactId> out;
  out.reserve(bits::count(condition(node), words));
  bits::forEach(condition(node), words, [&](FactId f) { out.push_back(f); });
  return out;
}

namespace {

// Uniform-cost search with integer action costs up to this keeps its open list in buckets.
constexpr double kMaxBucketCost = 1000;

// The open list. Uniform-cost search with integer costs pops conditions by (g, node id), which a
// bucket queue gives in O(1): one FIFO per g, and node ids grow in push order. Every other case
// is a binary heap over (f, tie, node id). Both keep stale entries (superseded nodes) for the
// caller to skip, so the two orders are the same.
class OpenList {
 public:
  struct Entry {
    double f, tie;
    std::uint32_t node;
    bool operator>(const Entry& o) const {
      if (f != o.f) return f > o.f;
      if (tie != o.tie) return tie > o.tie;
      return node > o.node;
    }
  };
  explicit OpenList(bool buckets) : buckets_(buckets) {}

  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  std::size_t bytes() const { return bucketed_capacity_ * 4 + heap_.capacity() * sizeof(Entry); }
  void push(const Entry& e) {
    ++size_;
    if (!buckets_) {
      heap_.push_back(e);
      std::push_heap(heap_.begin(), heap_.end(), std::greater<Entry>());
      return;
    }
    auto b = static_cast<std::size_t>(e.f);
    if (b >= bucket_.size()) bucket_.resize(b + 1);
    std::vector<std::uint32_t>& list = bucket_[b];
    if (list.size() == list.capacity()) bucketed_capacity_ += std::max<std::size_t>(list.capacity(), 8);
    list.push_back(e.node);
  }
  // The smallest entry; the list must not be empty.
  Entry top() {
    if (!buckets_) return heap_.front();
    while (head_ == bucket_[current_].size()) {  // a bucket once drained is never pushed again
      std::vector<std::uint32_t>().swap(bucket_[current_]);
      ++current_;
      head_ = 0;
    }
    return {static_cast<double>(current_), 0, bucket_[current_][head_]};
  }
  void pop() {
    --size_;
    if (!buckets_) {
      std::pop_heap(heap_.begin(), heap_.end(), std::greater<Entry>());
      heap_.pop_back();
      return;
    }
    top();
    ++head_;
  }

 private:
  bool buckets_;
  std::size_t size_ = 0;
  std::vector<Entry> heap_;
  std::vector<std::vector<std::uint32_t>> bucket_;  // by g
  std::size_t current_ = 0, head_ = 0;               // the next entry: bucket_[current_][head_]
  std::size_t bucketed_capacity_ = 0;
};

}  // namespace

RegressionPlanner::RegressionPlanner(const SymbolicTask& task, const TaskAnalysis& analysis)
    : task_(task), analysis_(analysis), words_(analysis.words) {
  const std::size_t a_count = task.actions.size();
  achievers_.resize(task.numFacts());
  pre_bits_.assign(a_count * words_, 0);
  add_bits_.assign(a_count * words_, 0);
  del_bits_.assign(a_count * words_, 0);
  for (GroundActionId a = 0; a < a_count; ++a) {
    const GroundAction& action = task.actions[a];
    for (FactId f : action.pre) bits::set(&pre_bits_[a * words_], f);
    for (FactId f : action.add) bits::set(&add_bits_[a * words_], f);
    for (FactId f : action.del) bits::set(&del_bits_[a * words_], f);
    if (!analysis.action_reachable[a]) continue;  // can never run: useless in regression
    for (FactId f : action.add) achievers_[f].push_back(a);
  }
  init_bits_.assign(words_, 0);
  for (FactId f : task.init) bits::set(init_bits_.data(), f);
  integer_costs_ = std::all_of(task.actions.begin(), task.actions.end(), [](const GroundAction& a) {
    return a.cost >= 0 && a.cost <= kMaxBucketCost && a.cost == static_cast<double>(static_cast<int>(a.cost));
  });

  blocked_bits_.assign(a_count * words_, 0);
  for (GroundActionId a = 0; a < a_count; ++a) {
    Word* blocked = &blocked_bits_[a * words_];
    for (FactId q : task.actions[a].pre) {
      const Word* row = analysis.row(q);
      for (std::size_t i = 0; i < words_; ++i) blocked[i] |= ~row[i];
    }
    const Word* add = &add_bits_[a * words_];
    const Word* del = &del_bits_[a * words_];
    for (std::size_t i = 0; i < words_; ++i) blocked[i] = (blocked[i] & ~add[i]) | del[i];
  }

  // Trie order: explored conditions (the index) are mostly nearer the goal than the conditions
  // queried later, which have traded far facts for facts near the initial state. Facts far from
  // the initial state (high h_add) first, then, so a query misses on the first level of a path.
  std::vector<FactId> order(task.numFacts());
  for (FactId f = 0; f < order.size(); ++f) order[f] = f;
  std::vector<std::size_t> degree(task.numFacts(), 0);
  for (const GroundAction& action : task.actions) {
    for (FactId f : action.pre) ++degree[f];
    for (FactId f : action.add) ++degree[f];
    for (FactId f : action.del) ++degree[f];
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](FactId a, FactId b) { return degree[a] < degree[b]; });
  fact_rank_.assign(task.numFacts(), 0);
  for (std::uint32_t r = 0; r < order.size(); ++r) fact_rank_[order[r]] = r;
}

// One search: the per-run state (Drake's Context) around the shared, immutable planner tables.
// kFixedWords > 0 fixes the width of a condition at compile time (the common sizes, up to 256
// facts), so every bitset loop below is unrolled; 0 reads it from the planner.
template <std::size_t kFixedWords>
class RegressionSearch {
 public:
  RegressionSearch(const RegressionPlanner& planner, const SearchOptions& options,
                   const Goal& goal)
      : p_(planner), options_(options), w_(kFixedWords ? kFixedWords : planner.words_),
        // Only A* asks for a subset below the largest stored g (see SubsumptionIndex).
        explored_(rankFor(planner, goal), options.mode == SearchMode::AStar),
        open_(planner.integer_costs_ && options.mode == SearchMode::Ucs) {
    result_.words = w_;
    seen_stamp_.assign(planner.task_.actions.size(), 0);
  }

  SearchResult run(const Goal& goal);

 private:
  // Goal facts first in the trie (most conditions hold some of them, and they share the path),
  // then the facts fewest actions mention.
  static std::vector<std::uint32_t> rankFor(const RegressionPlanner& planner, const Goal& goal) {
    std::vector<std::uint32_t> rank = planner.fact_rank_;
    for (FactId f : goal.facts) rank[f] = 0;
    return rank;
  }

  std::size_t w() const { return kFixedWords ? kFixedWords : w_; }
  std::uint32_t addNode(const Word* condition, std::uint64_t hash, double g,
                        std::uint32_t parent, GroundActionId action, SearchNode::Status status);
  const Word* cond(std::uint32_t node) const { return &result_.conditions[node * w()]; }
  double heuristic(const Word* condition) const;
  void push(std::uint32_t node);
  void expand(std::uint32_t node);
  // Hash set of generated conditions -> their latest node.
  // A slot holds (hash tag << 32 | node + 1), 0 when empty (so a fresh table is calloc's zero
  // pages): the tag saves touching the arena on most mismatches.
  struct Slot {
    std::uint64_t* entry;
    std::uint64_t tag;
    std::uint32_t node() const { return static_cast<std::uint32_t>(*entry) - 1; }
    bool empty() const { return *entry == 0; }
    void set(std::uint32_t node) { *entry = tag | (std::uint64_t{node} + 1); }
  };
  Slot findSlot(const Word* condition, std::uint64_t hash);
  void growTable();
  void noteFrontier(const Word* condition, double g, std::uint32_t node);
  bool optimal() const {
    return options_.mode == SearchMode::Ucs || options_.mode == SearchMode::AStar;
  }
  std::size_t bytesInUse() const;
  void finishWithSolution(std::uint32_t node);

  const RegressionPlanner& p_;
  const SearchOptions& options_;
  const std::size_t w_;
  SearchResult result_;
  SubsumptionIndex explored_;
  OpenList open_;
  PodArray<std::uint64_t> table_;  // open addressing over generated conditions
  PodArray<std::uint64_t> hashes_;  // per node: its condition's hash
  PodArray<std::uint8_t> replaced_;  // per node: a cheaper node took its slot
  std::size_t table_used_ = 0;
  std::vector<std::uint32_t> seen_stamp_;  // per action: the expansion that last considered it
  std::uint32_t stamp_ = 0;
  struct Child {
    std::uint64_t hash;
    GroundActionId action;
    std::size_t mutex_before;  // blocked candidates before this one
  };
  std::vector<Child> children_;  // of the expansion under way; conditions in child_words_
  PodArray<Word> child_words_;
  // Best solution found at generation time (the optimal orders confirm it at pop time).
  std::uint32_t incumbent_ = model::kNone;
  struct Closest {
    std::size_t unmet;
    double h;  // h_add from the initial state
    double g;
    std::uint32_t node;
  };
  std::vector<Closest> closest_;
};

template <std::size_t W>
std::uint32_t RegressionSearch<W>::addNode(const Word* condition, std::uint64_t hash, double g,
                                           std::uint32_t parent, GroundActionId action,
                                           SearchNode::Status status) {
  auto id = static_cast<std::uint32_t>(result_.nodes.size());
  hashes_.push_back(hash);
  replaced_.push_back(0);
  result_.nodes.push_back(SearchNode{g, parent, action, status});
  result_.conditions.append(condition, w());
  return id;
}

template <std::size_t W>
double RegressionSearch<W>::heuristic(const Word* condition) const {
  const TaskAnalysis& a = p_.analysis_;
  double h = 0;
  switch (options_.mode) {
    case SearchMode::Ucs: return 0;
    case SearchMode::AStar:
      bits::forEach(condition, w(), [&](FactId f) { h = std::max(h, a.h_max[f]); });
      return h;
    case SearchMode::Greedy:
    case SearchMode::Weighted:
      bits::forEach(condition, w(), [&](FactId f) { h += a.h_add[f]; });
      return h;
  }
  return 0;
}

template <std::size_t W>
void RegressionSearch<W>::push(std::uint32_t node) {
  const SearchNode& n = result_.nodes[node];
  double h = heuristic(cond(node));
  double f = 0, tie = 0;
  switch (options_.mode) {
    case SearchMode::Ucs: f = n.g; break;
    case SearchMode::AStar: f = n.g + h; tie = h; break;
    case SearchMode::Greedy: f = h; tie = n.g; break;
    case SearchMode::Weighted: f = n.g + options_.weight * h; tie = h; break;
  }
  open_.push({f, tie, node});
}

template <std::size_t W>
typename RegressionSearch<W>::Slot RegressionSearch<W>::findSlot(const Word* condition,
                                                                 std::uint64_t h) {
  std::size_t mask = table_.size() - 1;
  std::uint64_t tag = (h >> 32) << 32;
  for (std::size_t i = h & mask;; i = (i + 1) & mask) {
    std::uint64_t& entry = table_[i];
    if (entry == 0) return {&entry, tag};
    if ((entry & ~std::uint64_t{0xffffffff}) == tag &&
        bits::equal(cond(static_cast<std::uint32_t>(entry) - 1), condition, w()))
      return {&entry, tag};
  }
}

template <std::size_t W>
void RegressionSearch<W>::growTable() {
  // Every node is in the table but those a cheaper node replaced, and entries are distinct
  // conditions: so the nodes go in id order (reading their stored hashes in sequence) each to the
  // first free slot from its hash, and no condition is read again.
  table_ = PodArray<std::uint64_t>::zeroed(std::max<std::size_t>(1024, table_.size() * 2));
  const std::size_t mask = table_.size() - 1;
  for (std::uint32_t node = 0; node < hashes_.size(); ++node) {
    if (replaced_[node]) continue;
    std::uint64_t h = hashes_[node];
    std::size_t i = h & mask;
    while (table_[i] != 0) i = (i + 1) & mask;
    table_[i] = ((h >> 32) << 32) | (std::uint64_t{node} + 1);
  }
}

template <std::size_t W>
void RegressionSearch<W>::noteFrontier(const Word* condition, double g, std::uint32_t node) {
  // Closest = fewest facts the initial state lacks, then the smallest relaxed distance from the
  // initial state (h_add), then the smallest cost to the goal.
  if (options_.closest_kept == 0) return;
  Closest candidate{bits::countMinus(condition, p_.init_bits_.data(), w()), 0, g, node};
  bool full = closest_.size() == options_.closest_kept;
  if (full && candidate.unmet > closest_.back().unmet) return;
  bits::forEach(condition, w(), [&](FactId f) { candidate.h += p_.analysis_.h_add[f]; });
  auto better = [](const Closest& a, const Closest& b) {
    if (a.unmet != b.unmet) return a.unmet < b.unmet;
    if (a.h != b.h) return a.h < b.h;
    return a.g < b.g;
  };
  if (full && !better(candidate, closest_.back())) return;
  closest_.insert(std::upper_bound(closest_.begin(), closest_.end(), candidate, better), candidate);
  if (closest_.size() > options_.closest_kept) closest_.pop_back();
}

template <std::size_t W>
std::size_t RegressionSearch<W>::bytesInUse() const {
  return result_.conditions.capacity() * sizeof(Word) +
         result_.nodes.capacity() * sizeof(SearchNode) +
         (table_.capacity() + hashes_.capacity()) * 8 + replaced_.capacity() + open_.bytes() +
         explored_.bytes() + result_.expanded.capacity() * 4;
}

template <std::size_t W>
void RegressionSearch<W>::expand(std::uint32_t node) {
  // Two passes: first every child's condition and hash (prefetching its hash-table slot, the
  // search's main cache miss), then the children in the same order against the table. The order
  // and the counts are those of generating and looking up one child at a time.
  const SymbolicTask& task = p_.task_;
  ++stamp_;
  children_.clear();
  child_words_.clear();
  std::size_t mutex = 0;  // blocked candidates so far, in candidate order
  const Word* c = cond(node);
  const std::size_t mask = table_.size() - 1;
  bits::forEach(c, w(), [&](FactId fact) {
    for (GroundActionId a : p_.achievers_[fact]) {
      if (seen_stamp_[a] == stamp_) continue;
      seen_stamp_[a] = stamp_;
      // Relevant (deletes nothing of c) and not mutex: pairs within c were checked when c was
      // made, pairs within pre(a) when a was found reachable, so only pre(a) x (c \ add(a)) is
      // left, and blocked_bits_ holds exactly the facts that would break it.
      if (bits::intersects(&p_.blocked_bits_[a * w()], c, w())) {
        if (!bits::intersects(&p_.del_bits_[a * w()], c, w())) ++mutex;
        continue;
      }
      const Word* add = &p_.add_bits_[a * w()];
      const Word* pre = &p_.pre_bits_[a * w()];
      std::size_t at = child_words_.size();
      child_words_.resize(at + w());
      Word* child = child_words_.data() + at;
      for (std::size_t i = 0; i < w(); ++i) child[i] = (c[i] & ~add[i]) | pre[i];
      std::uint64_t hash = bits::hash(child, w());
      __builtin_prefetch(table_.data() + (hash & mask));
      children_.push_back({hash, a, mutex});
    }
  });
  const double g = result_.nodes[node].g;
  for (std::size_t k = 0; k < children_.size(); ++k) {
    const Child& ch = children_[k];
    const Word* child = child_words_.data() + k * w();
    const double child_g = g + task.actions[ch.action].cost;
    Slot slot = findSlot(child, ch.hash);
    if (!slot.empty()) {
      SearchNode& old = result_.nodes[slot.node()];
      if (!optimal() || old.g <= child_g) {
        ++result_.stats.pruned_duplicate;
        continue;
      }
      // A cheaper way to an open condition: the old node is superseded (skipped at pop).
      old.status = SearchNode::Status::Superseded;
      replaced_[slot.node()] = 1;
    }
    // Subsumption is checked when a condition is popped, not here: one query per expansion
    // instead of one per child, and by then more explored conditions can subsume it.
    bool fresh_slot = slot.empty();
    std::uint32_t id = addNode(child, ch.hash, child_g, node, ch.action, SearchNode::Status::Open);
    slot.set(id);  // the slot stays valid: the table does not grow until below
    if (fresh_slot && ++table_used_ * 2 > table_.size()) growTable();
    ++result_.stats.generated;
    noteFrontier(cond(id), child_g, id);
    if (bits::isSubset(cond(id), p_.init_bits_.data(), w())) {
      if (incumbent_ == model::kNone || child_g < result_.nodes[incumbent_].g) incumbent_ = id;
      if (!optimal()) {  // greedy stops here: count only the candidates looked at before
        result_.stats.pruned_mutex += ch.mutex_before;
        return;
      }
    }
    push(id);
  }
  result_.stats.pruned_mutex += mutex;
}

template <std::size_t W>
void RegressionSearch<W>::finishWithSolution(std::uint32_t node) {
  result_.outcome = SearchOutcome::Solved;
  result_.solution = node;
  result_.cost = result_.nodes[node].g;
  for (std::uint32_t n = node; result_.nodes[n].parent != model::kNone; n = result_.nodes[n].parent)
    result_.plan.push_back(result_.nodes[n].action);
}

template <std::size_t W>
SearchResult RegressionSearch<W>::run(const Goal& goal) {
  auto start = std::chrono::steady_clock::now();
  std::vector<Word> root(w(), 0);
  for (FactId f : goal.facts) bits::set(root.data(), f);
  result_.nodes.reserve(4096);
  result_.conditions.reserve(4096 * w());
  const std::uint64_t root_hash = bits::hash(root.data(), w());
  std::uint32_t root_id = addNode(root.data(), root_hash, 0, model::kNone, model::kNone,
                                  SearchNode::Status::Open);
  growTable();
  findSlot(cond(root_id), root_hash).set(root_id);
  table_used_ = 1;
  auto finish = [&]() {
    for (const Closest& c : closest_) result_.closest.push_back(c.node);
    result_.stats.peak_bytes = std::max(result_.stats.peak_bytes, bytesInUse());
    result_.stats.index_visits = explored_.visited();
    result_.stats.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return std::move(result_);
  };

  if (!goal.impossible.empty() || !p_.analysis_.consistent(cond(root_id))) {
    result_.nodes[root_id].status = SearchNode::Status::DeadEnd;
    noteFrontier(cond(root_id), 0, root_id);
    result_.outcome = SearchOutcome::Unsolvable;
    return finish();
  }
  if (bits::isSubset(cond(root_id), p_.init_bits_.data(), w())) {
    finishWithSolution(root_id);
    return finish();
  }
  noteFrontier(cond(root_id), 0, root_id);
  push(root_id);
  while (!open_.empty()) {
    OpenList::Entry top = open_.top();
    if (incumbent_ != model::kNone &&
        (!optimal() || top.f >= result_.nodes[incumbent_].g)) break;
    open_.pop();
    SearchNode& n = result_.nodes[top.node];
    if (n.status != SearchNode::Status::Open) continue;
    if (options_.subsumption &&
        explored_.containsSubsetOf(cond(top.node),
                                   optimal() ? n.g : SubsumptionIndex::kAnyCost)) {
      n.status = SearchNode::Status::Superseded;
      ++result_.stats.pruned_subsumed;
      continue;
    }
    if (options_.max_expansions && result_.stats.expanded >= options_.max_expansions) {
      result_.outcome = SearchOutcome::LimitReached;
      result_.limit = "expansions (" + std::to_string(options_.max_expansions) + ")";
      return finish();
    }
    if ((result_.stats.expanded & 1023) == 0) {
      std::size_t bytes = bytesInUse();
      result_.stats.peak_bytes = std::max(result_.stats.peak_bytes, bytes);
      if (bytes > options_.max_bytes) {
        result_.outcome = SearchOutcome::LimitReached;
        result_.limit = "memory (" + std::to_string(options_.max_bytes >> 20) + " MiB)";
        return finish();
      }
    }
    n.status = SearchNode::Status::Expanded;
    ++result_.stats.expanded;
    result_.expanded.push_back(top.node);
    if (options_.subsumption) explored_.insert(cond(top.node), w(), n.g);
    expand(top.node);
    if (incumbent_ != model::kNone && !optimal()) break;
  }
  if (incumbent_ != model::kNone) {
    finishWithSolution(incumbent_);
  } else {
    result_.outcome = SearchOutcome::Unsolvable;
  }
  return finish();
}

template <std::size_t kFixedWords>
SearchResult RegressionPlanner::searchWith(const Goal& goal, const SearchOptions& options) const {
  RegressionSearch<kFixedWords> search(*this, options, goal);
  return search.run(goal);
}

SearchResult RegressionPlanner::search(const Goal& goal, const SearchOptions& options) const {
  switch (words_) {
    case 1: return searchWith<1>(goal, options);
    case 2: return searchWith<2>(goal, options);
    case 3: return searchWith<3>(goal, options);
    case 4: return searchWith<4>(goal, options);
    default: return searchWith<0>(goal, options);
  }
}

}  // namespace btgc::plan
