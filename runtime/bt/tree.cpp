// Building the executable Tree from model::BtNode data, and the per-run RunContext.
#include <stdexcept>
#include <string>

#include "runtime/bt/bt.h"
#include "runtime/bt/nodes.h"

namespace btgc::bt {

const char* statusName(NodeStatus status) {
  switch (status) {
    case NodeStatus::Idle:
      return "IDLE";
    case NodeStatus::Running:
      return "RUNNING";
    case NodeStatus::Success:
      return "SUCCESS";
    case NodeStatus::Failure:
      return "FAILURE";
  }
  return "?";
}

const char* kindName(model::BtNode::Kind kind) {
  switch (kind) {
    case model::BtNode::Kind::Sequence:
      return "Sequence";
    case model::BtNode::Kind::Fallback:
      return "Fallback";
    case model::BtNode::Kind::ReactiveSequence:
      return "ReactiveSequence";
    case model::BtNode::Kind::ReactiveFallback:
      return "ReactiveFallback";
    case model::BtNode::Kind::Condition:
      return "Condition";
    case model::BtNode::Kind::Action:
      return "Action";
  }
  return "?";
}

std::string leafLabel(const model::BtNode& leaf, const LeafNames& names) {
  const bool is_action = leaf.kind == model::BtNode::Kind::Action;
  std::string label = leaf.negated ? "not " : "";
  const model::Domain* domain = names.domain;
  if (domain && is_action && leaf.id < domain->actions.size()) {
    label += domain->nameOf(domain->actions[leaf.id].name);
  } else if (domain && !is_action && leaf.id < domain->predicates.size()) {
    label += domain->nameOf(domain->predicates[leaf.id].name);
  } else {
    label += (is_action ? "action" : "predicate") + std::to_string(leaf.id);
  }
  label += '(';
  for (std::size_t i = 0; i < leaf.args.size(); ++i) {
    if (i) label += ", ";
    const model::ObjectIndex arg = leaf.args[i];
    if (domain && names.task_set && arg < names.task_set->objects.size()) {
      label += domain->nameOf(names.task_set->objects[arg].name);
    } else {
      label += std::to_string(arg);
    }
  }
  return label + ')';
}

// ---------- Tree

namespace {

struct TreeBuilder {
  const LeafNames& names;
  std::vector<std::unique_ptr<TreeNode>>& nodes;
  std::vector<NodeIndex>& parents;
  std::vector<std::string>& labels;

  TreeNode* add(const model::BtNode& data, NodeIndex parent) {
    const NodeIndex index = static_cast<NodeIndex>(nodes.size());
    using Kind = model::BtNode::Kind;
    std::unique_ptr<TreeNode> node;
    switch (data.kind) {
      case Kind::Sequence:
        node = std::make_unique<SequenceNode>(index, data);
        break;
      case Kind::Fallback:
        node = std::make_unique<FallbackNode>(index, data);
        break;
      case Kind::ReactiveSequence:
        node = std::make_unique<ReactiveNode>(index, data, NodeStatus::Failure);
        break;
      case Kind::ReactiveFallback:
        node = std::make_unique<ReactiveNode>(index, data, NodeStatus::Success);
        break;
      case Kind::Condition:
        node = std::make_unique<ConditionNode>(index, data);
        break;
      case Kind::Action:
        node = std::make_unique<ActionNode>(index, data);
        break;
    }
    if (isLeaf(data.kind) && !data.children.empty()) {
      throw std::invalid_argument(std::string("a ") + kindName(data.kind) +
                                  " leaf of a behavior tree has children");
    }
    TreeNode* raw = node.get();
    nodes.push_back(std::move(node));
    parents.push_back(parent);
    labels.push_back(isLeaf(data.kind) ? leafLabel(data, names) : kindName(data.kind));
    for (const model::BtNode& child : data.children) {
      static_cast<ControlNode*>(raw)->addChild(add(child, index));
    }
    return raw;
  }
};

}  // namespace

Tree::Tree(model::BtNode root, LeafNames names)
    : data_(std::make_unique<model::BtNode>(std::move(root))) {
  TreeBuilder builder{names, nodes_, parents_, labels_};
  builder.add(*data_, model::kNone);
}

Tree::~Tree() = default;
Tree::Tree(Tree&&) noexcept = default;
Tree& Tree::operator=(Tree&&) noexcept = default;

std::size_t Tree::size() const { return nodes_.size(); }
const TreeNode& Tree::node(NodeIndex index) const { return *nodes_.at(index); }
model::BtNode::Kind Tree::kind(NodeIndex index) const { return nodes_.at(index)->data().kind; }
const std::string& Tree::label(NodeIndex index) const { return labels_.at(index); }
NodeIndex Tree::parent(NodeIndex index) const { return parents_.at(index); }
const model::BtNode& Tree::data(NodeIndex index) const { return nodes_.at(index)->data(); }

// ---------- RunContext

RunContext::RunContext(const Tree& tree, Backend& backend)
    : tree_(tree), backend_(backend), nodes_(tree.size()) {}

RunContext::~RunContext() {
  // A context dropped mid-run must not leave policies running in the backend.
  for (NodeState& state : nodes_) {
    if (state.action) state.action->halt();
  }
}

void RunContext::setStatus(NodeIndex index, NodeStatus status, std::string reason) {
  NodeState& state = nodes_[index];
  if (state.status == status) return;
  changes_.push_back(StatusChange{index, state.status, status, std::move(reason)});
  state.status = status;
}

NodeStatus RunContext::tickOnce() {
  changes_.clear();
  const NodeStatus status = tree_.root().executeTick(*this);
  if (status != NodeStatus::Running) tree_.root().haltAndReset(*this);
  return status;
}

void RunContext::haltTree() { tree_.root().haltAndReset(*this); }

}  // namespace btgc::bt
