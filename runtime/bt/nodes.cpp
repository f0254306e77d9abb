#include "runtime/bt/nodes.h"

#include <stdexcept>
#include <string>

namespace btgc::bt {

NodeStatus TreeNode::executeTick(RunContext& run) const {
  const NodeStatus status = tick(run);
  if (status == NodeStatus::Idle) {
    // BT.CPP throws LogicError here too: IDLE is not an outcome, it is a backend bug.
    throw std::logic_error("behavior tree node " + std::to_string(index_) +
                           " returned IDLE from a tick");
  }
  run.setStatus(index_, status);
  return status;
}

void TreeNode::haltAndReset(RunContext& run) const {
  if (run.status(index_) == NodeStatus::Running) halt(run);
  run.setStatus(index_, NodeStatus::Idle);
}

// ---------- control nodes

void ControlNode::halt(RunContext& run) const {
  run.cursor(index()) = 0;
  resetChildren(run);
}

void ControlNode::resetChildren(RunContext& run) const {
  for (const TreeNode* child : children_) child->haltAndReset(run);
}

void ControlNode::haltChild(RunContext& run, std::size_t i) const {
  children_[i]->haltAndReset(run);
}

NodeStatus SequenceNode::tick(RunContext& run) const {
  run.setStatus(index(), NodeStatus::Running);
  std::uint32_t& current = run.cursor(index());
  while (current < children().size()) {
    switch (children()[current]->executeTick(run)) {
      case NodeStatus::Running:
        return NodeStatus::Running;  // resume here on the next tick: earlier children are skipped
      case NodeStatus::Failure:
        resetChildren(run);
        current = 0;
        return NodeStatus::Failure;
      default:
        ++current;
    }
  }
  resetChildren(run);
  current = 0;
  return NodeStatus::Success;
}

NodeStatus FallbackNode::tick(RunContext& run) const {
  run.setStatus(index(), NodeStatus::Running);
  std::uint32_t& current = run.cursor(index());
  while (current < children().size()) {
    switch (children()[current]->executeTick(run)) {
      case NodeStatus::Running:
        return NodeStatus::Running;
      case NodeStatus::Success:
        resetChildren(run);
        current = 0;
        return NodeStatus::Success;
      default:
        ++current;
    }
  }
  resetChildren(run);
  current = 0;
  return NodeStatus::Failure;
}

NodeStatus ReactiveNode::tick(RunContext& run) const {
  run.setStatus(index(), NodeStatus::Running);
  for (std::size_t i = 0; i < children().size(); ++i) {
    const NodeStatus status = children()[i]->executeTick(run);
    if (status == NodeStatus::Running) {
      // As BT.CPP v4: every other child goes back to IDLE, so a later child that was RUNNING
      // (now preempted by an earlier one) is halted and earlier ones are re-evaluated next tick.
      for (std::size_t j = 0; j < children().size(); ++j) {
        if (j != i) haltChild(run, j);
      }
      return NodeStatus::Running;
    }
    if (status == stop_on_) {
      resetChildren(run);  // halts a running later child: the earlier one changed the outcome
      return stop_on_;
    }
  }
  resetChildren(run);
  return stop_on_ == NodeStatus::Failure ? NodeStatus::Success : NodeStatus::Failure;
}

// ---------- leaves

NodeStatus ConditionNode::tick(RunContext& run) const {
  const bool holds = run.backend().holds(data()) != data().negated;
  return holds ? NodeStatus::Success : NodeStatus::Failure;
}

NodeStatus ActionNode::tick(RunContext& run) const {
  std::unique_ptr<ActionRun>& execution = run.actionRun(index());
  NodeStatus status = run.status(index());
  if (status == NodeStatus::Idle) {
    execution = run.backend().startAction(data());
    if (!execution) throw std::logic_error("Backend::startAction returned no ActionRun");
    status = execution->start();
  } else if (status == NodeStatus::Running) {
    status = execution->tick();
  } else {
    return status;  // completed and not yet reset by its parent: BT.CPP returns it again
  }
  if (status != NodeStatus::Running) {
    if (status == NodeStatus::Failure) run.setStatus(index(), status, execution->failureReason());
    execution.reset();  // the execution is over; a later tick starts a new one
  }
  return status;
}

void ActionNode::halt(RunContext& run) const {
  std::unique_ptr<ActionRun>& execution = run.actionRun(index());
  if (execution) execution->halt();
  execution.reset();
}

}  // namespace btgc::bt
