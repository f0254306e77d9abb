#include "bench/plan/baseline/baseline.h"

#include <algorithm>
#include <chrono>
#include <queue>

#include "bench/plan/baseline/subsumption_index.h"

namespace btgc::plan::baseline {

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
class RegressionSearch {
 public:
  RegressionSearch(const RegressionPlanner& planner, const SearchOptions& options,
                   const Goal& goal)
      : p_(planner), options_(options), w_(planner.words_), explored_(rankFor(planner, goal)) {
    result_.words = w_;
    seen_stamp_.assign(planner.task_.actions.size(), 0);
    scratch_.assign(w_, 0);
  }

  SearchResult run(const Goal& goal);

 private:
  // Goal facts stay in most conditions until they are regressed away: they go last in the trie.
  static std::vector<std::uint32_t> rankFor(const RegressionPlanner& planner, const Goal& goal) {
    std::vector<std::uint32_t> rank = planner.fact_rank_;
    for (FactId f : goal.facts) rank[f] = 0;
    return rank;
  }

  struct OpenEntry {
    double f, tie;
    std::uint32_t node;
    bool operator>(const OpenEntry& o) const {
      if (f != o.f) return f > o.f;
      if (tie != o.tie) return tie > o.tie;
      return node > o.node;
    }
  };

  std::uint32_t addNode(const Word* condition, double g, std::uint32_t parent,
                        GroundActionId action, SearchNode::Status status);
  const Word* cond(std::uint32_t node) const { return &result_.conditions[node * w_]; }
  double heuristic(const Word* condition) const;
  void push(std::uint32_t node);
  void expand(std::uint32_t node);
  // Hash set of generated conditions -> their latest node.
  // A slot holds (hash tag << 32 | node): the tag saves touching the arena on most mismatches.
  struct Slot {
    std::uint64_t* entry;
    std::uint64_t tag;
    std::uint32_t node() const { return static_cast<std::uint32_t>(*entry); }
    bool empty() const { return *entry == kEmptySlot; }
    void set(std::uint32_t node) { *entry = tag | node; }
  };
  static constexpr std::uint64_t kEmptySlot = ~std::uint64_t{0};
  Slot findSlot(const Word* condition);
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
  std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<OpenEntry>> open_;
  std::vector<std::uint64_t> table_;  // open addressing over generated conditions
  std::size_t table_used_ = 0;
  std::vector<std::uint32_t> seen_stamp_;  // per action: the expansion that last considered it
  std::uint32_t stamp_ = 0;
  std::vector<Word> scratch_;
  std::vector<FactId> facts_scratch_;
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

std::uint32_t RegressionSearch::addNode(const Word* condition, double g, std::uint32_t parent,
                                        GroundActionId action, SearchNode::Status status) {
  auto id = static_cast<std::uint32_t>(result_.nodes.size());
  result_.nodes.push_back(SearchNode{g, parent, action, status});
  result_.conditions.append(condition, w_);  // (the result's arrays are PodArrays now)
  return id;
}

double RegressionSearch::heuristic(const Word* condition) const {
  const TaskAnalysis& a = p_.analysis_;
  double h = 0;
  switch (options_.mode) {
    case SearchMode::Ucs: return 0;
    case SearchMode::AStar:
      bits::forEach(condition, w_, [&](FactId f) { h = std::max(h, a.h_max[f]); });
      return h;
    case SearchMode::Greedy:
    case SearchMode::Weighted:
      bits::forEach(condition, w_, [&](FactId f) { h += a.h_add[f]; });
      return h;
  }
  return 0;
}

void RegressionSearch::push(std::uint32_t node) {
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

RegressionSearch::Slot RegressionSearch::findSlot(const Word* condition) {
  std::size_t mask = table_.size() - 1;
  std::uint64_t h = bits::hash(condition, w_);
  std::uint64_t tag = (h >> 32) << 32;
  if (tag == (kEmptySlot & ~std::uint64_t{0xffffffff})) tag = 0;  // never looks empty
  for (std::size_t i = h & mask;; i = (i + 1) & mask) {
    std::uint64_t& entry = table_[i];
    if (entry == kEmptySlot) return {&entry, tag};
    if ((entry & ~std::uint64_t{0xffffffff}) == tag &&
        bits::equal(cond(static_cast<std::uint32_t>(entry)), condition, w_))
      return {&entry, tag};
  }
}

void RegressionSearch::growTable() {
  std::vector<std::uint64_t> old = std::move(table_);
  table_.assign(std::max<std::size_t>(1024, old.size() * 2), kEmptySlot);
  for (std::uint64_t entry : old)
    if (entry != kEmptySlot) {
      auto node = static_cast<std::uint32_t>(entry);
      findSlot(cond(node)).set(node);
    }
}

void RegressionSearch::noteFrontier(const Word* condition, double g, std::uint32_t node) {
  // Closest = fewest facts the initial state lacks, then the smallest relaxed distance from the
  // initial state (h_add), then the smallest cost to the goal.
  if (options_.closest_kept == 0) return;
  Closest candidate{bits::countMinus(condition, p_.init_bits_.data(), w_), 0, g, node};
  bool full = closest_.size() == options_.closest_kept;
  if (full && candidate.unmet > closest_.back().unmet) return;
  bits::forEach(condition, w_, [&](FactId f) { candidate.h += p_.analysis_.h_add[f]; });
  auto better = [](const Closest& a, const Closest& b) {
    if (a.unmet != b.unmet) return a.unmet < b.unmet;
    if (a.h != b.h) return a.h < b.h;
    return a.g < b.g;
  };
  if (full && !better(candidate, closest_.back())) return;
  closest_.insert(std::upper_bound(closest_.begin(), closest_.end(), candidate, better), candidate);
  if (closest_.size() > options_.closest_kept) closest_.pop_back();
}

std::size_t RegressionSearch::bytesInUse() const {
  return result_.conditions.capacity() * sizeof(Word) +
         result_.nodes.capacity() * sizeof(SearchNode) + table_.capacity() * 8 +
         open_.size() * sizeof(OpenEntry) + explored_.bytes() +
         result_.expanded.capacity() * 4;
}

void RegressionSearch::expand(std::uint32_t node) {
  const SymbolicTask& task = p_.task_;
  ++stamp_;
  facts_scratch_.clear();
  bits::forEach(cond(node), w_, [&](FactId f) { facts_scratch_.push_back(f); });
  const double g = result_.nodes[node].g;
  for (FactId fact : facts_scratch_) {
    for (GroundActionId a : p_.achievers_[fact]) {
      if (seen_stamp_[a] == stamp_) continue;
      seen_stamp_[a] = stamp_;
      const Word* c = cond(node);  // re-read: addNode may have moved the arena
      // Relevant (deletes nothing of c) and not mutex: pairs within c were checked when c was
      // made, pairs within pre(a) when a was found reachable, so only pre(a) x (c \ add(a)) is
      // left, and blocked_bits_ holds exactly the facts that would break it.
      if (bits::intersects(&p_.blocked_bits_[a * w_], c, w_)) {
        if (!bits::intersects(&p_.del_bits_[a * w_], c, w_)) ++result_.stats.pruned_mutex;
        continue;
      }
      const Word* add = &p_.add_bits_[a * w_];
      const Word* pre = &p_.pre_bits_[a * w_];
      Word* child = scratch_.data();
      for (std::size_t i = 0; i < w_; ++i) child[i] = (c[i] & ~add[i]) | pre[i];
      const double child_g = g + task.actions[a].cost;
      Slot slot = findSlot(child);
      if (!slot.empty()) {
        SearchNode& old = result_.nodes[slot.node()];
        if (!optimal() || old.g <= child_g) {
          ++result_.stats.pruned_duplicate;
          continue;
        }
        // A cheaper way to an open condition: the old node is superseded (skipped at pop).
        old.status = SearchNode::Status::Superseded;
      }
      // Subsumption is checked when a condition is popped, not here: one query per expansion
      // instead of one per child, and by then more explored conditions can subsume it.
      bool fresh_slot = slot.empty();
      std::uint32_t id = addNode(child, child_g, node, a, SearchNode::Status::Open);
      slot.set(id);  // the slot stays valid: the table does not grow until below
      if (fresh_slot && ++table_used_ * 2 > table_.size()) growTable();
      ++result_.stats.generated;
      noteFrontier(cond(id), child_g, id);
      if (bits::isSubset(cond(id), p_.init_bits_.data(), w_)) {
        if (incumbent_ == model::kNone || child_g < result_.nodes[incumbent_].g) incumbent_ = id;
        if (!optimal()) return;
      }
      push(id);
    }
  }
}

void RegressionSearch::finishWithSolution(std::uint32_t node) {
  result_.outcome = SearchOutcome::Solved;
  result_.solution = node;
  result_.cost = result_.nodes[node].g;
  for (std::uint32_t n = node; result_.nodes[n].parent != model::kNone; n = result_.nodes[n].parent)
    result_.plan.push_back(result_.nodes[n].action);
}

SearchResult RegressionSearch::run(const Goal& goal) {
  auto start = std::chrono::steady_clock::now();
  std::vector<Word> root(w_, 0);
  for (FactId f : goal.facts) bits::set(root.data(), f);
  std::uint32_t root_id = addNode(root.data(), 0, model::kNone, model::kNone,
                                  SearchNode::Status::Open);
  result_.nodes.reserve(4096);
  result_.conditions.reserve(4096 * w_);
  growTable();
  findSlot(cond(root_id)).set(root_id);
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
  if (bits::isSubset(cond(root_id), p_.init_bits_.data(), w_)) {
    finishWithSolution(root_id);
    return finish();
  }
  noteFrontier(cond(root_id), 0, root_id);
  push(root_id);
  while (!open_.empty()) {
    OpenEntry top = open_.top();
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
    if (options_.subsumption) explored_.insert(result_.facts(top.node), result_.nodes[top.node].g);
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

SearchResult RegressionPlanner::search(const Goal& goal, const SearchOptions& options) const {
  RegressionSearch search(*this, options, goal);
  return search.run(goal);
}

}  // namespace btgc::plan::baseline
