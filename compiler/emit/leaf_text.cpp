#include "compiler/emit/leaf_text.h"

#include "compiler/emit/emit.h"

namespace btgc::emit {

const char* kindName(model::BtNode::Kind kind) {
  using Kind = model::BtNode::Kind;
  switch (kind) {
    case Kind::Sequence: return "Sequence";
    case Kind::Fallback: return "Fallback";
    case Kind::ReactiveSequence: return "ReactiveSequence";
    case Kind::ReactiveFallback: return "ReactiveFallback";
    case Kind::Condition: return "Condition";
    case Kind::Action: return "Action";
  }
  return "?";
}

std::string objectName(const model::Domain& domain, const model::TaskSet& set,
                       model::ObjectIndex object) {
  return object < set.objects.size() ? domain.nameOf(set.objects[object].name) : "?";
}

std::string leafText(const model::Domain& domain, const model::TaskSet& set,
                     const model::BtNode& leaf) {
  std::string name;
  if (leaf.kind == model::BtNode::Kind::Action)
    name = leaf.id < domain.actions.size() ? domain.nameOf(domain.actions[leaf.id].name) : "?";
  else
    name = leaf.id < domain.predicates.size() ? domain.nameOf(domain.predicates[leaf.id].name) : "?";
  std::string out = (leaf.negated ? "not " : "") + name + "(";
  for (std::size_t i = 0; i < leaf.args.size(); ++i)
    out += (i ? ", " : "") + objectName(domain, set, leaf.args[i]);
  return out + ")";
}

const model::TaskSet& taskSetOf(const model::Domain& domain, const model::BehaviorTree& tree) {
  return domain.task_sets.at(tree.task_set < domain.task_sets.size() ? tree.task_set : 0);
}

std::string treeId(const model::Domain& domain, const model::BehaviorTree& tree, bool qualified) {
  const model::TaskSet& set = taskSetOf(domain, tree);
  std::string task = tree.task < set.tasks.size() ? domain.nameOf(set.tasks[tree.task].name)
                                                  : "task" + std::to_string(tree.task);
  return qualified ? domain.nameOf(set.name) + "_" + task : task;
}

std::string actionText(const model::Domain& domain, const model::TaskSet& set,
                       const plan::ActionInstance& action) {
  model::BtNode leaf;
  leaf.kind = model::BtNode::Kind::Action;
  leaf.id = action.action;
  leaf.args = action.args;
  return leafText(domain, set, leaf);
}

}  // namespace btgc::emit
