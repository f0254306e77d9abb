// Reading a behavior tree back from BehaviorTree.CPP v4 XML (what `btgc plan --format xml`
// writes, or a tree edited in Groot2) into the plain tree data the executor runs.
//
// Understood: <root BTCPP_format="4" main_tree_to_execute=...>, <BehaviorTree ID=...>, the
// control nodes Sequence, Fallback, ReactiveSequence, ReactiveFallback, <Inverter> around a
// condition (a negated condition), leaves in compact form (<Pick r="panda" x="a" s="table"/>) or
// explicit form (<Action ID="Pick" .../>, <Condition ID="On" .../>). Ports are the parameters of
// the action or predicate, by name; values are object names of the task set. <TreeNodesModel>
// is skipped. Every problem is a diagnostic (E083-E086) pointing into the XML file.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "compiler/base/source.h"
#include "compiler/diagnostics/diagnostics.h"
#include "compiler/model/behavior_tree.h"

namespace btgc::bt {

// The tree to run from `file` (already in `sources`): the <BehaviorTree> whose ID is `task_name`,
// else the main tree, else the only one. nullopt after reporting at least one error.
std::optional<model::BehaviorTree> readTreeXml(FileId file, const SourceMap& sources,
                                               const model::Domain& domain, std::uint32_t task_set,
                                               std::uint32_t task, DiagnosticSink& diags);

}  // namespace btgc::bt
