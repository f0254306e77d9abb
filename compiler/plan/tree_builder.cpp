#include "compiler/plan/tree_builder.h"

#include <algorithm>

namespace btgc::plan {

const char* treeScopeName(TreeScope scope) {
  return scope == TreeScope::Explored ? "explored" : "path";
}

bool parseTreeScope(const std::string& text, TreeScope& scope) {
  if (text == "explored") scope = TreeScope::Explored;
  else if (text == "path") scope = TreeScope::Path;
  else return false;
  return true;
}

std::size_t treeSize(const model::BtNode& node) {
  std::size_t n = 1;
  for (const model::BtNode& child : node.children) n += treeSize(child);
  return n;
}

namespace {

using Kind = model::BtNode::Kind;

class TreeBuilder {
 public:
  TreeBuilder(const SymbolicTask& task, const SearchResult& search, const TreeOptions& options)
      : task_(task), search_(search), options_(options),
        children_(search.nodes.size()), included_(search.nodes.size(), false) {
    // Conditions print their facts in reading order; rank every fact once instead of comparing
    // predicates and argument lists in every condition.
    std::vector<FactId> all(task.numFacts());
    for (FactId f = 0; f < all.size(); ++f) all[f] = f;
    all = readingOrder(task, std::move(all));
    reading_rank_.resize(all.size());
    for (std::uint32_t r = 0; r < all.size(); ++r) reading_rank_[all[r]] = r;
  }

  void include(std::uint32_t node) {
    // With its ancestors, so every included node hangs under the root.
    while (node != model::kNone && !included_[node]) {
      included_[node] = true;
      std::uint32_t parent = search_.nodes[node].parent;
      if (parent != model::kNone) children_[parent].push_back(node);
      node = parent;
    }
  }

  model::BtNode build() {
    for (auto& list : children_)
      std::sort(list.begin(), list.end(), [&](std::uint32_t a, std::uint32_t b) {
        double ga = search_.nodes[a].g, gb = search_.nodes[b].g;
        return ga != gb ? ga < gb : a < b;
      });
    return subtree(0);
  }

 private:
  Kind sequence() const { return options_.reactive ? Kind::ReactiveSequence : Kind::Sequence; }
  Kind fallback() const { return options_.reactive ? Kind::ReactiveFallback : Kind::Fallback; }

  model::BtNode leaf(FactId f) const {
    const Fact& fact = task_.facts[f];
    model::BtNode n;
    n.kind = Kind::Condition;
    n.id = fact.predicate;
    n.args = fact.args;
    n.negated = fact.negated;
    return n;
  }

  model::BtNode actionLeaf(GroundActionId a) const {
    model::BtNode n;
    n.kind = Kind::Action;
    n.id = task_.actions[a].schema;
    n.args = task_.actions[a].args;
    return n;
  }

  // Appends the condition leaves of `facts` to `out`.
  void appendConditions(const std::vector<FactId>& facts, std::vector<model::BtNode>& out) const {
    std::vector<FactId> ordered = facts;
    std::sort(ordered.begin(), ordered.end(),
              [&](FactId a, FactId b) { return reading_rank_[a] < reading_rank_[b]; });
    out.reserve(out.size() + ordered.size() + 1);  // + 1: the action that often follows
    for (FactId f : ordered) out.push_back(leaf(f));
  }

  // A condition as one node: a single leaf, or a (non-reactive: leaves never run) Sequence.
  model::BtNode conditionNode(const std::vector<FactId>& facts) const {
    if (facts.size() == 1) return leaf(facts[0]);
    model::BtNode seq;
    seq.kind = Kind::Sequence;
    appendConditions(facts, seq.children);
    return seq;
  }

  // The node that makes node's condition true: the condition itself, or a Fallback over it and
  // the branches of its children.
  model::BtNode subtree(std::uint32_t node) {
    std::vector<FactId> facts = search_.facts(node);
    if (children_[node].empty()) return conditionNode(facts);
    model::BtNode fb;
    fb.kind = fallback();
    fb.children.reserve(1 + children_[node].size());
    if (!facts.empty()) fb.children.push_back(conditionNode(facts));
    appendBranches(children_[node], fb.children);
    return fb;
  }

  struct LeafBranch {
    std::vector<FactId> facts;
    GroundActionId action;
  };

  void appendBranches(const std::vector<std::uint32_t>& kids, std::vector<model::BtNode>& out) {
    std::vector<LeafBranch> run;
    auto flush = [&]() {
      factor(run, out);
      run.clear();
    };
    for (std::uint32_t kid : kids) {
      if (children_[kid].empty()) {
        run.push_back({search_.facts(kid), search_.nodes[kid].action});
        continue;
      }
      flush();
      model::BtNode seq;
      seq.kind = sequence();
      seq.children.reserve(2);
      seq.children.push_back(subtree(kid));
      seq.children.push_back(actionLeaf(search_.nodes[kid].action));
      out.push_back(std::move(seq));
    }
    flush();
  }

  model::BtNode leafBranch(const LeafBranch& b) const {
    if (b.facts.empty()) return actionLeaf(b.action);
    model::BtNode seq;
    seq.kind = sequence();
    appendConditions(b.facts, seq.children);
    seq.children.push_back(actionLeaf(b.action));
    return seq;
  }

  // Consecutive leaf branches sharing facts X become Sequence(X, Fallback(branches without X)),
  // when that saves more leaves than the two control nodes it adds.
  void factor(const std::vector<LeafBranch>& run, std::vector<model::BtNode>& out) const {
    std::size_t i = 0;
    while (i < run.size()) {
      // The facts run[i..j) share; not copied from run[i] until a second branch shares some.
      std::vector<FactId> shared;
      std::size_t j = i + 1;
      if (options_.factor_conditions) {
        for (; j < run.size(); ++j) {
          const std::vector<FactId>& so_far = j == i + 1 ? run[i].facts : shared;
          std::vector<FactId> next;
          next.reserve(so_far.size());
          std::set_intersection(so_far.begin(), so_far.end(), run[j].facts.begin(),
                                run[j].facts.end(), std::back_inserter(next));
          if (next.empty()) break;
          shared = std::move(next);
        }
      }
      std::size_t count = j - i;
      if (count < 2 || shared.size() * (count - 1) <= 2) {
        out.push_back(leafBranch(run[i]));
        ++i;
        continue;
      }
      std::vector<LeafBranch> rest;
      for (std::size_t k = i; k < j; ++k) {
        LeafBranch b{{}, run[k].action};
        b.facts.reserve(run[k].facts.size());
        std::set_difference(run[k].facts.begin(), run[k].facts.end(), shared.begin(),
                            shared.end(), std::back_inserter(b.facts));
        rest.push_back(std::move(b));
      }
      model::BtNode seq;
      seq.kind = sequence();
      appendConditions(shared, seq.children);
      model::BtNode fb;
      fb.kind = fallback();
      factor(rest, fb.children);
      if (fb.children.size() == 1) seq.children.push_back(std::move(fb.children[0]));
      else seq.children.push_back(std::move(fb));
      out.push_back(std::move(seq));
      i = j;
    }
  }

  const SymbolicTask& task_;
  const SearchResult& search_;
  const TreeOptions& options_;
  std::vector<std::vector<std::uint32_t>> children_;
  std::vector<bool> included_;
  std::vector<std::uint32_t> reading_rank_;  // per fact: its place in readingOrder
};

}  // namespace

model::BtNode BuildTree(const SymbolicTask& task, const SearchResult& search,
                        const TreeOptions& options) {
  TreeBuilder builder(task, search, options);
  builder.include(0);
  if (options.scope == TreeScope::Explored)
    for (std::uint32_t node : search.expanded) builder.include(node);
  if (search.solution != model::kNone) builder.include(search.solution);
  return builder.build();
}

model::BtNode BuildPartialTree(const SymbolicTask& task, const SearchResult& search,
                               const std::vector<std::uint32_t>& nodes,
                               const TreeOptions& options) {
  TreeBuilder builder(task, search, options);
  builder.include(0);
  for (std::uint32_t node : nodes) builder.include(node);
  return builder.build();
}

}  // namespace btgc::plan
