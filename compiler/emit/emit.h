// Emit phase: behavior trees, planning contexts and the domain itself as text other tools read.
//   - BehaviorTree.CPP v4 XML, with a <TreeNodesModel> so Groot2 opens the file;
//   - Graphviz DOT; JSON; an indented text form for terminals;
//   - PDDL (domain + one problem per task) for standard planners and validators;
//   - the planning context of a failed task, for humans (text) and for tools (JSON).
// Every function returns the text; writing files (atomically) is the driver's job.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "compiler/model/behavior_tree.h"
#include "compiler/model/domain.h"
#include "compiler/plan/plan.h"

namespace btgc::emit {

// The ID a tree gets in XML/DOT/JSON: the task's name, or "<TaskSet>_<task>" when the trees come
// from more than one task set.
std::string treeId(const model::Domain& domain, const model::BehaviorTree& tree, bool qualified);

// BehaviorTree.CPP v4: <root BTCPP_format="4" main_tree_to_execute="<first tree>">, one
// <BehaviorTree ID=...> per tree, leaves in the compact form (<Pick r="panda" x="a"/>) with ports
// named after the predicate's or action's parameters, negated conditions under <Inverter>, and a
// <TreeNodesModel> declaring every action and predicate of the domain with its input ports.
std::string BtcppXml(const model::Domain& domain, const std::vector<model::BehaviorTree>& trees);

// The port name of a parameter: its own name, unless BT.CPP reserves it ("name", "ID", "_x").
std::string portName(const std::string& parameter);

// Graphviz: one digraph, a cluster per tree when there are several.
std::string Dot(const model::Domain& domain, const std::vector<model::BehaviorTree>& trees);

// {"format": "btgc-behavior-trees", "version": 1, "trees": [{"id", "task_set", "task", "root"}]}.
std::string Json(const model::Domain& domain, const std::vector<model::BehaviorTree>& trees);

// A whole planning run as one JSON document: the trees of the solved tasks (as Json() writes
// them), and for each task its outcome, cost, plan, search counts (no timings: the document is
// reproducible) and, when it was not solved, its planning context (as ContextJson() writes it).
std::string PlanJson(const model::Domain& domain, const std::vector<plan::PlanResult>& results);

// An indented drawing for terminals, one tree after another.
std::string Text(const model::Domain& domain, const std::vector<model::BehaviorTree>& trees);
std::string Text(const model::Domain& domain, const model::TaskSet& set, const model::BtNode& root);

// PDDL: STRIPS with typing, plus negative preconditions, universal deletes (`_`) and action costs
// when the domain uses them. Actions with holes are left out (and listed in `skipped`).
struct PddlFiles {
  std::string domain;
  std::vector<std::pair<std::string, std::string>> problems;  // file name, text
  std::vector<std::string> skipped;  // "action 'Stack' has holes (?) and is not exported"
};
PddlFiles Pddl(const model::Domain& domain);

// Why a task has no tree, for humans: the planning context as a short report.
std::string ContextText(const model::Domain& domain, const model::TaskSet& set,
                        const std::string& task_name, const plan::PlanningContext& context);
// The same as JSON (the shape the grounding engine's proposers read).
std::string ContextJson(const model::Domain& domain, const model::TaskSet& set,
                        const plan::PlanningContext& context);

// "Pick(panda, a, table)".
std::string actionText(const model::Domain& domain, const model::TaskSet& set,
                       const plan::ActionInstance& action);

}  // namespace btgc::emit
