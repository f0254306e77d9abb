// The node classes, with BehaviorTree.CPP v4 semantics. Nodes are immutable; their run state
// (status, resume cursor, running action) lives in the RunContext passed to every call.
//
//   Sequence           memory: resumes at the RUNNING child; FAILURE or completion resets it.
//   Fallback           memory: resumes at the RUNNING child; SUCCESS or exhaustion resets it.
//   ReactiveSequence   re-ticks from the first child every tick; when a child is RUNNING every
//                      other child is halted; a FAILURE halts them all.
//   ReactiveFallback   the same with SUCCESS and FAILURE exchanged.
//   Condition          SUCCESS/FAILURE from the backend, evaluated on every tick that reaches it.
//   Action             asynchronous: start -> RUNNING while the policy runs -> SUCCESS/FAILURE;
//                      a halt stops the policy.
#pragma once

#include <vector>

#include "runtime/bt/bt.h"

namespace btgc::bt {

class TreeNode {
 public:
  TreeNode(NodeIndex index, const model::BtNode& data) : index_(index), data_(data) {}
  virtual ~TreeNode() = default;

  // Ticks the node and records the status it returns (BT.CPP's executeTick()).
  NodeStatus executeTick(RunContext& run) const;
  // Halts the node if it is RUNNING, then resets it to IDLE (BT.CPP's haltNode + resetStatus).
  void haltAndReset(RunContext& run) const;
  NodeStatus status(const RunContext& run) const { return run.status(index_); }

  NodeIndex index() const { return index_; }
  const model::BtNode& data() const { return data_; }

 protected:
  // Stops whatever the node runs; called only while it is RUNNING. Does not touch its status.
  virtual void halt(RunContext& run) const = 0;

 private:
  virtual NodeStatus tick(RunContext& run) const = 0;

  NodeIndex index_;
  const model::BtNode& data_;
};

class ControlNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  void addChild(const TreeNode* child) { children_.push_back(child); }
  const std::vector<const TreeNode*>& children() const { return children_; }

 protected:
  void halt(RunContext& run) const override;  // resets the cursor and all children
  void resetChildren(RunContext& run) const;  // halts running children, all to IDLE
  void haltChild(RunContext& run, std::size_t i) const;

 private:
  std::vector<const TreeNode*> children_;
};

class SequenceNode final : public ControlNode {
 public:
  using ControlNode::ControlNode;

 private:
  NodeStatus tick(RunContext& run) const override;
};

class FallbackNode final : public ControlNode {
 public:
  using ControlNode::ControlNode;

 private:
  NodeStatus tick(RunContext& run) const override;
};

// ReactiveSequence and ReactiveFallback differ only in which child outcome ends the tick.
class ReactiveNode final : public ControlNode {
 public:
  // `stop_on` = FAILURE for a ReactiveSequence, SUCCESS for a ReactiveFallback.
  ReactiveNode(NodeIndex index, const model::BtNode& data, NodeStatus stop_on)
      : ControlNode(index, data), stop_on_(stop_on) {}

 private:
  NodeStatus tick(RunContext& run) const override;
  NodeStatus stop_on_;
};

class ConditionNode final : public TreeNode {
 public:
  using TreeNode::TreeNode;

 protected:
  void halt(RunContext&) const override {}

 private:
  NodeStatus tick(RunContext& run) const override;
};

class ActionNode final : public TreeNode {
 public:
  using TreeNode::TreeNode;

 protected:
  void halt(RunContext& run) const override;

 private:
  NodeStatus tick(RunContext& run) const override;
};

}  // namespace btgc::bt
