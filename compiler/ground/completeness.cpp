#include "compiler/ground/completeness.h"

#include <algorithm>

namespace btgc::ground {

namespace {

std::string instanceText(const model::Domain& d, const model::TaskSet& set,
                         const plan::ActionInstance& a) {
  if (a.action >= d.actions.size()) return "?";
  return bindingText(d, set, d.actions[a.action], a.args);
}

model::LiteralSet clause(const std::vector<model::Literal>& literals, const model::LiteralSet& as) {
  model::LiteralSet out;
  out.literals = literals;
  out.span = as.span;
  return out;
}

}  // namespace

std::shared_ptr<model::Domain> buildDomain(const GroundingContext& ctx, ModelSet set,
                                           std::vector<std::uint32_t>* action_schema) {
  auto d = std::make_shared<model::Domain>(ctx.domain);
  d->actions.clear();
  if (action_schema) action_schema->clear();
  for (std::uint32_t i = 0; i < ctx.schemas.size(); ++i) {
    const SchemaState& s = ctx.schemas[i];
    const ActionModel* m = nullptr;
    model::PolicyId chosen = model::kNone;
    if (set == ModelSet::WithCandidates && s.candidate) m = &*s.candidate;
    if (!m && s.verified) {
      m = &s.verified->model;
      chosen = s.verified->policy;
    }
    if (!m) continue;
    model::ActionSchema a = s.schema.decl;
    a.pre = clause(m->pre, a.pre);
    a.add = clause(m->add, a.add);
    a.del = clause(m->del, a.del);
    if (chosen != model::kNone) {  // the template that was verified comes first
      a.policies.erase(std::remove(a.policies.begin(), a.policies.end(), chosen), a.policies.end());
      a.policies.insert(a.policies.begin(), chosen);
    }
    d->actions.push_back(std::move(a));
    if (action_schema) action_schema->push_back(i);
  }
  return d;
}

namespace {

plan::PlanOptions groundingPlanOptions() {
  plan::PlanOptions options;
  options.search.max_expansions = 200000;
  return options;
}

}  // namespace

std::size_t tasksSolved(const model::Domain& domain, const std::vector<FailedTask>* only) {
  std::size_t solved = 0;
  for (std::uint32_t t = 0; t < domain.task_sets.size(); ++t) {
    plan::PlanOptions options = groundingPlanOptions();
    if (only) {
      for (const FailedTask& f : *only)
        if (f.task_set == t) options.tasks.push_back(f.task);
      if (options.tasks.empty()) continue;
    }
    for (const plan::TaskPlan& tp : plan::Plan(domain, t, options).tasks)
      solved += tp.outcome == plan::SearchOutcome::Solved;
  }
  return solved;
}

PlanCheck planAll(const GroundingContext& ctx, ModelSet set) {
  PlanCheck check;
  check.domain = buildDomain(ctx, set, &check.action_schema);
  const plan::PlanOptions options = groundingPlanOptions();
  for (std::uint32_t t = 0; t < check.domain->task_sets.size(); ++t) {
    const model::TaskSet& ts = check.domain->task_sets[t];
    plan::PlanResult result = plan::Plan(*check.domain, t, options);
    for (plan::TaskPlan& tp : result.tasks) {
      TaskOutcome o;
      o.task_set = t;
      o.task = tp.task;
      o.name = check.domain->nameOf(ts.name) + "/" + check.domain->nameOf(ts.tasks[tp.task].name);
      o.planned = tp.outcome == plan::SearchOutcome::Solved;
      if (o.planned) {
        ++check.solved;
        o.tree = tp.tree;
        for (const plan::ActionInstance& a : tp.plan) o.plan.push_back(instanceText(*check.domain, ts, a));
      } else if (tp.context) {
        o.missing = describeContext(*check.domain, ts, *tp.context);
        check.failed.push_back({t, tp.task, *tp.context});
      } else {
        o.missing = "the planner stopped without a context";
        check.failed.push_back({t, tp.task, {}});
      }
      check.tasks.push_back(std::move(o));
    }
  }
  return check;
}

std::string describeContext(const model::Domain& d, const model::TaskSet& set,
                            const plan::PlanningContext& c) {
  std::vector<std::string> parts;
  for (const model::GroundLiteral& g : c.impossible_goals)
    parts.push_back("goal " + d.toString(g, set) + " can never hold (nothing changes it)");
  for (const plan::MissingAchiever& m : c.missing_achievers) {
    std::string p = "no action adds " + d.toString(m.literal, set);
    if (!m.needed_by.empty()) p += " (needed by " + instanceText(d, set, m.needed_by.front()) + ")";
    if (!m.blocked_achievers.empty()) {
      const plan::BlockedAchiever& b = m.blocked_achievers.front();
      p += "; " + instanceText(d, set, b.action) + " would, but needs " + d.toString(b.blocking, set);
    }
    parts.push_back(p);
  }
  for (const plan::UnreachablePrecondition& u : c.unreachable_preconditions)
    parts.push_back("precondition " + d.toString(u.literal, set) + " of " +
                    instanceText(d, set, u.action) + " is never reachable");
  if (parts.empty() && !c.closest.empty()) {
    std::string p = "closest condition lacks";
    for (const model::GroundLiteral& g : c.closest.front().unmet) p += " " + d.toString(g, set);
    parts.push_back(p);
  }
  if (!c.stopped_by.empty()) parts.push_back("search stopped by " + c.stopped_by);
  if (parts.empty()) parts.push_back("no sequence of the known actions reaches the goal");
  std::string out;
  for (std::size_t i = 0; i < parts.size() && i < 4; ++i) out += (i ? "; " : "") + parts[i];
  if (parts.size() > 4) out += "; and " + std::to_string(parts.size() - 4) + " more";
  return out;
}

}  // namespace btgc::ground
