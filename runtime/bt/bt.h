// The behavior-tree executor: BehaviorTree.CPP v4 semantics over the plain tree data of
// compiler/model/behavior_tree.h. The split is Drake's System/Context one: a Tree is immutable
// (built once from a model::BtNode), and every run keeps its state — node statuses, the child a
// Sequence resumes at, the running action executions — in its own RunContext. So one Tree can be
// run many times, in parallel, against different Backends.
//
// A Backend is the world the leaves talk to: it evaluates Condition leaves and starts Action
// leaves. runtime/bt/symbolic_backend.h has a backend over sets of ground atoms (symbolic
// execution); runtime/sense has the physical one (Simbody).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "compiler/model/behavior_tree.h"

namespace btgc::bt {

enum class NodeStatus : std::uint8_t { Idle, Running, Success, Failure };
const char* statusName(NodeStatus status);  // "IDLE", "RUNNING", "SUCCESS", "FAILURE"

// One execution of an Action leaf's policy. Like BT.CPP's StatefulActionNode: start() is called
// on the first tick (onStart), tick() on every later tick while it is RUNNING (onRunning), and
// halt() when a reactive parent preempts it (onHalted); after halt() no call follows.
class ActionRun {
 public:
  virtual ~ActionRun() = default;
  virtual NodeStatus start() = 0;  // RUNNING, SUCCESS or FAILURE, never IDLE
  virtual NodeStatus tick() = 0;   // RUNNING, SUCCESS or FAILURE, never IDLE
  virtual void halt() = 0;         // stops the policy
  // Why the run failed, for timelines and traces ("precondition Clear(b) does not hold").
  virtual std::string failureReason() const { return {}; }
};

class Backend {
 public:
  virtual ~Backend() = default;
  // Whether the (non-negated) atom of a Condition leaf holds now. The executor applies negation.
  virtual bool holds(const model::BtNode& condition) = 0;
  // A fresh, not yet started execution of an Action leaf.
  virtual std::unique_ptr<ActionRun> startAction(const model::BtNode& action) = 0;
  // The backend's clock (s). The tick loop calls advance() between ticks; no wall clock anywhere.
  virtual double time() const = 0;
  virtual void advance(double dt) = 0;
  // Non-empty when the world cannot go on (a simulation that stalled): the run stops there, as
  // a FAILURE with this reason, instead of ticking on (or settling) in that world.
  virtual std::string fault() const { return {}; }
  // Extra fields for a trace line (joint values, object poses, the symbolic state...).
  virtual void addTraceFields(nlohmann::ordered_json& line) const {}
};

using NodeIndex = std::uint32_t;  // preorder index of a node in its Tree; the root is 0

const char* kindName(model::BtNode::Kind kind);  // "ReactiveSequence", "Condition", ...
inline bool isLeaf(model::BtNode::Kind kind) {
  return kind == model::BtNode::Kind::Condition || kind == model::BtNode::Kind::Action;
}

// Human-readable names for leaves: "Pick(panda, a, table)", "not Clear(a)". Without a Domain the
// names are "action3(0, 1)" / "predicate2(1)".
struct LeafNames {
  const model::Domain* domain = nullptr;
  const model::TaskSet* task_set = nullptr;
};
std::string leafLabel(const model::BtNode& leaf, const LeafNames& names);

class TreeNode;
class RunContext;

// The executable tree: one node object per model::BtNode, in preorder. Immutable once built.
class Tree {
 public:
  explicit Tree(model::BtNode root, LeafNames names = {});
  ~Tree();
  Tree(Tree&&) noexcept;
  Tree& operator=(Tree&&) noexcept;

  std::size_t size() const;
  const TreeNode& node(NodeIndex index) const;
  const TreeNode& root() const { return node(0); }
  model::BtNode::Kind kind(NodeIndex index) const;
  const std::string& label(NodeIndex index) const;  // "ReactiveSequence", "Pick(panda, a, b)"
  NodeIndex parent(NodeIndex index) const;          // model::kNone for the root
  const model::BtNode& data(NodeIndex index) const;

 private:
  // An owned copy, on the heap so that the nodes' references into it survive moves.
  std::unique_ptr<model::BtNode> data_;
  std::vector<std::unique_ptr<TreeNode>> nodes_;
  std::vector<NodeIndex> parents_;
  std::vector<std::string> labels_;
};

// A status transition of one node, in the order they happen during a tick (BT.CPP's
// StatusChangeLogger sees the same sequence). RUNNING -> IDLE is a halt.
struct StatusChange {
  NodeIndex node = 0;
  NodeStatus from = NodeStatus::Idle;
  NodeStatus to = NodeStatus::Idle;
  std::string reason;  // an action's failure reason, else empty
};

// The state of one run of a Tree against one Backend.
class RunContext {
 public:
  RunContext(const Tree& tree, Backend& backend);
  ~RunContext();
  RunContext(const RunContext&) = delete;
  RunContext& operator=(const RunContext&) = delete;

  // One tick of the root; the transitions it caused are in lastChanges(). As in BT.CPP's
  // Tree::tickOnce, a root that completes is reset to IDLE afterwards, so the next tick restarts.
  NodeStatus tickOnce();
  // Halts every running node (stopping running policies), as when a run is abandoned.
  void haltTree();

  const Tree& tree() const { return tree_; }
  Backend& backend() { return backend_; }
  const Backend& backend() const { return backend_; }
  NodeStatus status(NodeIndex index) const { return nodes_[index].status; }
  const std::vector<StatusChange>& lastChanges() const { return changes_; }

  // ---- for node implementations (runtime/bt/nodes.h)
  void setStatus(NodeIndex index, NodeStatus status, std::string reason = {});
  std::uint32_t& cursor(NodeIndex index) { return nodes_[index].cursor; }
  std::unique_ptr<ActionRun>& actionRun(NodeIndex index) { return nodes_[index].action; }

 private:
  struct NodeState {
    NodeStatus status = NodeStatus::Idle;
    std::uint32_t cursor = 0;           // Sequence/Fallback: current child; reactive: running child
    std::unique_ptr<ActionRun> action;  // Action: the running execution
  };
  const Tree& tree_;
  Backend& backend_;
  std::vector<NodeState> nodes_;
  std::vector<StatusChange> changes_;
};

// ---- the tick loop

struct TickRecord {
  std::size_t tick = 0;  // 1-based
  double time = 0;       // backend time at which the tick happened
  NodeStatus root = NodeStatus::Idle;
  const std::vector<StatusChange>* changes = nullptr;
};

// Sees every tick of a run: the trace recorder, timelines, golden tests.
class TickObserver {
 public:
  virtual ~TickObserver() = default;
  virtual void onTick(const RunContext& run, const TickRecord& record) = 0;
};

struct RunOptions {
  double tick_period = 0.05;  // s of backend time between ticks (20 Hz)
  double max_time = 60.0;     // s of backend time; the run stops (and halts the tree) after it
  // s of backend time a FAILURE of the root waits before it is final: the world advances (no
  // action runs) and the root is ticked again. An action's own effect can make its precondition
  // false a moment before its goal is sensed (the hand opens, the block is still falling onto
  // the tower); a physical run gives the world that moment. 0: the first FAILURE ends the run.
  double settle_time = 0.0;
};

struct RunResult {
  NodeStatus status = NodeStatus::Idle;  // SUCCESS or FAILURE of the root; RUNNING on time-out
  bool timed_out = false;
  std::string fault;  // the backend's fault() that stopped the run
  std::size_t ticks = 0;
  double time = 0;  // backend time at the last tick
};

// Ticks the root at options.tick_period while the backend advances, until the root returns
// SUCCESS or FAILURE or the time limit passes (then the tree is halted).
RunResult run(const Tree& tree, Backend& backend, const RunOptions& options = {},
              TickObserver* observer = nullptr);

}  // namespace btgc::bt
