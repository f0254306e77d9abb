// A behavior tree as plain, immutable data: what the planner produces, the emitters write, and the
// runtime (runtime/bt) instantiates into executable nodes. Leaves refer to the Domain by id and to
// task-set objects by index, so a tree is meaningful together with its Domain and TaskSet.
#pragma once

#include <cstdint>
#include <vector>

#include "compiler/model/domain.h"

namespace btgc::model {

struct BtNode {
  enum class Kind : std::uint8_t {
    Sequence, Fallback, ReactiveSequence, ReactiveFallback, Condition, Action
  } kind = Kind::Sequence;
  std::uint32_t id = kNone;          // Condition: PredicateId; Action: ActionId
  std::vector<ObjectIndex> args;     // leaf arguments (task-set objects)
  bool negated = false;              // Condition only
  std::vector<BtNode> children;      // control nodes only
};

struct BehaviorTree {
  std::uint32_t task_set = kNone;    // index into Domain::task_sets
  std::uint32_t task = kNone;        // index into TaskSet::tasks
  BtNode root;
};

}  // namespace btgc::model
