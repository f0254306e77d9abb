// The planning context of a task without a tree, rendered for a person at a terminal and as JSON
// for tools (the grounding engine's proposers read the same fields).
#include <nlohmann/json.hpp>
#include <sstream>

#include "compiler/emit/emit.h"
#include "compiler/emit/leaf_text.h"

namespace btgc::emit {

namespace {

std::string literals(const model::Domain& d, const model::TaskSet& set,
                     const std::vector<model::GroundLiteral>& lits) {
  std::string out;
  for (std::size_t i = 0; i < lits.size(); ++i) out += (i ? ", " : "") + d.toString(lits[i], set);
  return out;
}

std::string actions(const model::Domain& d, const model::TaskSet& set,
                    const std::vector<plan::ActionInstance>& list) {
  std::string out;
  for (std::size_t i = 0; i < list.size(); ++i) out += (i ? ", " : "") + actionText(d, set, list[i]);
  return out;
}

// Indents every line of `text` by `pad`.
std::string indent(const std::string& text, const std::string& pad) {
  std::string out;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    out += pad + text.substr(start, end - start) + "\n";
    start = end + 1;
  }
  return out;
}

}  // namespace

std::string ContextText(const model::Domain& d, const model::TaskSet& set,
                        const std::string& task_name, const plan::PlanningContext& c) {
  std::ostringstream out;
  out << "task '" << task_name << "': no behavior tree under the action models\n";
  out << "  searched " << c.expanded << " condition(s), generated " << c.generated;
  if (c.stopped_by.empty()) out << "; the search space is exhausted\n";
  else out << "; stopped by the " << c.stopped_by << " limit (raise it to search further)\n";
  for (const model::GroundLiteral& g : c.impossible_goals)
    out << "  goal " << d.toString(g, set)
        << " can never hold: no action changes it and it is false initially\n";
  for (const model::GroundLiteral& g : c.unreachable_goals)
    out << "  goal " << d.toString(g, set) << " is unreachable: no sequence of actions achieves it\n";
  for (const auto& [a, b] : c.conflicting_goals)
    out << "  goals " << d.toString(a, set) << " and " << d.toString(b, set)
        << " never hold together: every state that has one lacks the other\n";
  for (const plan::MissingAchiever& m : c.missing_achievers) {
    out << "  nothing adds " << d.toString(m.literal, set) << " and it is false initially";
    if (!m.needed_by.empty()) out << "; needed by " << actions(d, set, m.needed_by);
    out << "\n";
    for (const plan::BlockedAchiever& b : m.blocked_achievers)
      out << "    " << actionText(d, set, b.action) << " would add it, but needs "
          << d.toString(b.blocking, set) << ", which never holds\n";
  }
  for (const plan::ConflictingPreconditions& p : c.conflicting_preconditions)
    out << "  " << actionText(d, set, p.action) << " needs " << d.toString(p.first, set) << " and "
        << d.toString(p.second, set) << " together, which no reachable state has\n";
  if (!c.unreachable_preconditions.empty()) {
    out << "  preconditions that never hold:\n";
    for (const plan::UnreachablePrecondition& u : c.unreachable_preconditions)
      out << "    " << d.toString(u.literal, set) << " of " << actionText(d, set, u.action) << "\n";
  }
  for (model::ActionId a : c.actions_with_holes)
    out << "  action '" << d.nameOf(d.actions[a].name)
        << "' has holes (?) and was not used: fill them (btgc ground) to plan with it\n";
  if (!c.closest.empty()) {
    out << "  closest conditions to the initial state (unmet literals first):\n";
    for (std::size_t i = 0; i < c.closest.size(); ++i) {
      const plan::FrontierCondition& f = c.closest[i];
      out << "    " << i + 1 << ". unmet: " << (f.unmet.empty() ? "(none)" : literals(d, set, f.unmet))
          << "\n       condition: " << literals(d, set, f.condition) << "\n";
      if (!f.then.empty()) out << "       then: " << actions(d, set, f.then) << "\n";
    }
  }
  if (!c.sketch.children.empty() || c.sketch.kind == model::BtNode::Kind::Condition) {
    out << "  partial tree:\n";
    out << indent(Text(d, set, c.sketch), "    ");
  }
  return out.str();
}

std::string ContextJson(const model::Domain& d, const model::TaskSet& set,
                        const plan::PlanningContext& c) {
  using JsonValue = nlohmann::ordered_json;
  auto lits = [&](const std::vector<model::GroundLiteral>& list) {
    JsonValue a = JsonValue::array();
    for (const model::GroundLiteral& l : list) a.push_back(d.toString(l, set));
    return a;
  };
  auto acts = [&](const std::vector<plan::ActionInstance>& list) {
    JsonValue a = JsonValue::array();
    for (const plan::ActionInstance& x : list) a.push_back(actionText(d, set, x));
    return a;
  };
  JsonValue j;
  j["expanded"] = c.expanded;
  j["generated"] = c.generated;
  j["stopped_by"] = c.stopped_by.empty() ? JsonValue(nullptr) : JsonValue(c.stopped_by);
  j["impossible_goals"] = lits(c.impossible_goals);
  j["unreachable_goals"] = lits(c.unreachable_goals);
  JsonValue conflicting_goals = JsonValue::array();
  for (const auto& [a, b] : c.conflicting_goals)
    conflicting_goals.push_back({d.toString(a, set), d.toString(b, set)});
  j["conflicting_goals"] = conflicting_goals;
  JsonValue missing = JsonValue::array();
  for (const plan::MissingAchiever& m : c.missing_achievers) {
    JsonValue e;
    e["literal"] = d.toString(m.literal, set);
    e["needed_by"] = acts(m.needed_by);
    JsonValue blocked = JsonValue::array();
    for (const plan::BlockedAchiever& b : m.blocked_achievers)
      blocked.push_back({{"action", actionText(d, set, b.action)},
                         {"blocking", d.toString(b.blocking, set)}});
    e["blocked_achievers"] = blocked;
    missing.push_back(e);
  }
  j["missing_achievers"] = missing;
  JsonValue unreachable = JsonValue::array();
  for (const plan::UnreachablePrecondition& u : c.unreachable_preconditions)
    unreachable.push_back({{"action", actionText(d, set, u.action)},
                           {"literal", d.toString(u.literal, set)}});
  j["unreachable_preconditions"] = unreachable;
  JsonValue conflicts = JsonValue::array();
  for (const plan::ConflictingPreconditions& p : c.conflicting_preconditions)
    conflicts.push_back({{"action", actionText(d, set, p.action)},
                         {"literals", {d.toString(p.first, set), d.toString(p.second, set)}}});
  j["conflicting_preconditions"] = conflicts;
  JsonValue closest = JsonValue::array();
  for (const plan::FrontierCondition& f : c.closest) {
    JsonValue e;
    e["condition"] = lits(f.condition);
    e["unmet"] = lits(f.unmet);
    e["then"] = acts(f.then);
    e["cost_to_goal"] = f.cost_to_goal;
    e["dead_end"] = f.dead_end;
    closest.push_back(e);
  }
  j["closest"] = closest;
  JsonValue holes = JsonValue::array();
  for (model::ActionId a : c.actions_with_holes) holes.push_back(d.nameOf(d.actions[a].name));
  j["actions_with_holes"] = holes;
  j["sketch"] = Text(d, set, c.sketch);
  return j.dump(2, ' ', false, JsonValue::error_handler_t::replace) + "\n";
}

}  // namespace btgc::emit
