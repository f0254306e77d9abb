// From a regression search to a behavior tree (BT Expansion's shape). Each included condition c
// becomes Fallback(c, Sequence(c1', a1), Sequence(c2', a2), ...) over its included children, so
// a tick runs the action of the first condition (in preorder) that holds: that action makes its
// parent condition hold, and the parent comes earlier in preorder, so every action moves strictly
// towards the root, which is the goal.
//
// Compaction: a condition is a Sequence of Condition leaves (or a single leaf); consecutive leaf
// siblings sharing facts X are factored into Sequence(X, Fallback(rest...)); every condition
// appears once (the search never expands a condition twice).
#pragma once

#include <cstdint>
#include <vector>

#include "compiler/model/behavior_tree.h"
#include "compiler/plan/search.h"
#include "compiler/plan/symbolic_task.h"

namespace btgc::plan {

enum class TreeScope : std::uint8_t {
  Explored,  // every expanded condition: reacts to any state the search covered (BT Expansion)
  Path,      // only the conditions on the solution path: the smallest correct tree
};
const char* treeScopeName(TreeScope scope);  // "explored", "path"
bool parseTreeScope(const std::string& text, TreeScope& scope);

struct TreeOptions {
  TreeScope scope = TreeScope::Explored;
  bool reactive = true;           // ReactiveSequence/ReactiveFallback: conditions re-checked every tick
  bool factor_conditions = true;
};

// The tree of a solved search.
model::BtNode BuildTree(const SymbolicTask& task, const SearchResult& search,
                        const TreeOptions& options);

// The tree over `nodes` and their ancestors (a sketch of a failed search, towards the frontier).
model::BtNode BuildPartialTree(const SymbolicTask& task, const SearchResult& search,
                               const std::vector<std::uint32_t>& nodes,
                               const TreeOptions& options);

// Number of nodes of a tree (control nodes and leaves).
std::size_t treeSize(const model::BtNode& node);

}  // namespace btgc::plan
