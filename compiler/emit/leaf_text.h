// Names shared by the emitters (internal to compiler/emit).
#pragma once

#include <string>

#include "compiler/model/behavior_tree.h"
#include "compiler/model/domain.h"

namespace btgc::emit {

// BT.CPP's node type names: "Sequence", "ReactiveFallback", ...
const char* kindName(model::BtNode::Kind kind);
// "On(a, b)", "not Clear(b)", "Pick(panda, a, table)".
std::string leafText(const model::Domain& domain, const model::TaskSet& set,
                     const model::BtNode& leaf);
std::string objectName(const model::Domain& domain, const model::TaskSet& set,
                       model::ObjectIndex object);
// The task set a tree belongs to (the first one when the index is out of range).
const model::TaskSet& taskSetOf(const model::Domain& domain, const model::BehaviorTree& tree);

}  // namespace btgc::emit
