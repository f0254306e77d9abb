#include "compiler/ground/report.h"

#include <cstdio>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

namespace btgc::ground {

using nlohmann::json;

namespace {

std::string percent(double v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.0f%%", 100 * v);
  return buf;
}

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s", s);
  return buf;
}

std::string clauseText(const model::Domain& d, const model::ActionSchema& a,
                       const std::vector<model::Literal>& lits) {
  if (lits.empty()) return "(none)";
  std::string out;
  for (std::size_t i = 0; i < lits.size(); ++i) out += (i ? ", " : "") + literalText(d, a, lits[i]);
  return out;
}

std::string statsText(const TrialStats& s) {
  std::string out = std::to_string(s.trials) + " trials: " + std::to_string(s.applicable) +
                    " started where pre holds, " + std::to_string(s.consistent) + " consistent";
  if (s.applicable) out += " (" + percent(s.rate()) + ")";
  if (s.policy_failures) out += ", " + std::to_string(s.policy_failures) + " policy failures";
  if (s.unrealized) {
    out += ", " + std::to_string(s.unrealized) + " starts not realizable";
    if (!s.unrealized_problem.empty()) out += " (e.g. " + s.unrealized_problem + ")";
  }
  return out;
}

const model::Domain& domainOf(const GroundResult& r) { return *r.domain; }

}  // namespace

std::string signature(const model::Domain& d, const model::ActionSchema& a) {
  std::string out = d.nameOf(a.name) + "(";
  for (std::size_t i = 0; i < a.params.size(); ++i)
    out += (i ? ", " : "") + d.nameOf(a.params[i].name) + ": " +
           d.nameOf(d.types.at(a.params[i].type.object_type).name);
  return out + ")";
}

std::string policyCall(const model::Domain& d, model::PolicyId policy,
                       const std::vector<double>& theta) {
  if (policy == model::kNone) return "(no policy)";
  const model::PolicyTemplate& p = d.policies.at(policy);
  std::string out = d.nameOf(p.name) + "(";
  for (std::size_t i = 0; i < p.hyperparams.size() && i < theta.size(); ++i)
    out += (i ? ", " : "") + d.nameOf(p.hyperparams[i].name) + "=" +
           model::formatQuantity(theta[i], p.hyperparams[i].kind);
  return out + ")";
}

std::vector<TaskSetMetrics> taskSetMetrics(const GroundResult& r) {
  std::vector<TaskSetMetrics> out;
  std::map<std::uint32_t, std::size_t> index;
  for (const TaskOutcome& t : r.tasks) {
    auto [it, inserted] = index.try_emplace(t.task_set, out.size());
    if (inserted) {
      TaskSetMetrics m;
      m.name = r.domain ? r.domain->nameOf(r.domain->task_sets.at(t.task_set).name) : "?";
      out.push_back(m);
    }
    TaskSetMetrics& m = out[it->second];
    ++m.tasks;
    m.planned += t.planned;
  }
  return out;
}

std::string reportText(const GroundResult& r, const GroundOptions& options,
                       const ReportOptions& report) {
  std::ostringstream out;
  const model::Domain& d = domainOf(r);
  std::string name = d.name.valid() ? d.nameOf(d.name) : "(unnamed)";
  if (r.complete && r.consistent) out << "grounded " << name << ": complete and consistent\n";
  else out << "grounded " << name << ": INCOMPLETE"
           << (r.interrupted ? " (stopped by " + r.stopped_by + ")" : "") << "\n";

  for (const TaskSetMetrics& m : taskSetMetrics(r))
    out << "  task set " << m.name << ": " << m.planned << "/" << m.tasks << " tasks planned (ASR "
        << percent(m.asr()) << ", CSR " << (m.csr() ? "yes" : "no") << ")\n";
  out << "  feedback cycles (FC): " << r.feedback_cycles << "\n";
  char space[64];
  std::snprintf(space, sizeof space, "2^%.0f", r.model_space_log2);
  out << "  candidate models: " << r.candidates_proposed << " proposed, " << r.candidates_verified
      << " verified (typed model space " << space << ")\n";
  std::size_t consistent = 0;
  for (const GroundedAction& a : r.actions) consistent += a.stats.consistent;
  out << "  trials: " << r.trials << ", seed " << options.seed;
  if (report.timings) out << ", wall time " << seconds(r.seconds);
  out << "\n";

  out << "\nActions\n";
  for (const GroundedAction& a : r.actions) {
    const model::ActionSchema& decl = a.schema.decl;
    out << "  " << signature(d, decl) << "  " << actionStatusName(a.status);
    if (a.status == ActionStatus::Verified) out << "  " << policyCall(d, a.policy, a.hyperparameters);
    if (a.from_cache) out << "  (from cache)";
    out << "\n";
    out << "    pre: " << clauseText(d, decl, a.model.pre) << "\n";
    out << "    add: " << clauseText(d, decl, a.model.add) << "\n";
    out << "    del: " << clauseText(d, decl, a.model.del) << "\n";
    if (!a.from_cache || a.stats.trials) out << "    " << statsText(a.stats) << "\n";
    if (a.per_policy.size() > 1)
      for (const auto& [policy, st] : a.per_policy)
        out << "      " << policy << ": " << statsText(st) << "\n";
    if (a.status != ActionStatus::Verified && !a.note.empty()) out << "    why: " << a.note << "\n";
  }

  if (!r.refinements.empty()) {
    out << "\nRefinements\n";
    for (const Refinement& ref : r.refinements)
      out << "  [cycle " << ref.cycle << "] " << ref.action << ": " << ref.kind << " " << ref.change
          << "\n      " << ref.evidence << "\n";
  }

  out << "\nTasks\n";
  for (const TaskOutcome& t : r.tasks) {
    out << "  " << t.name << ": ";
    if (t.planned) {
      out << "planned";
      if (!t.plan.empty()) {
        out << ":";
        for (std::size_t i = 0; i < t.plan.size(); ++i) out << (i ? ", " : " ") << t.plan[i];
      }
      out << "\n";
    } else {
      out << "NOT PLANNED: " << t.missing << "\n";
    }
  }

  if (!r.complete) {
    out << "\nMissing\n";
    bool any = false;
    for (const TaskOutcome& t : r.tasks)
      if (!t.planned) {
        out << "  " << t.name << " needs: " << t.missing << "\n";
        any = true;
      }
    for (const GroundedAction& a : r.actions)
      if (a.status != ActionStatus::Verified) {
        out << "  action " << d.nameOf(a.schema.decl.name) << " is " << actionStatusName(a.status)
            << (a.note.empty() ? "" : ": " + a.note) << "\n";
        any = true;
      }
    if (r.interrupted) {
      out << "  the run was stopped by " << r.stopped_by << " before it could finish\n";
      any = true;
    }
    if (!any) out << "  (nothing specific: the model space was exhausted)\n";
  }
  if (!r.notes.empty()) {
    out << "\nNotes\n";
    for (const std::string& n : r.notes) out << "  " << n << "\n";
  }
  return out.str();
}

std::string trialLogJsonl(const GroundResult& r) {
  const model::Domain& d = domainOf(r);
  std::string out;
  for (const TrialRecord& t : r.trial_log) {
    const model::TaskSet& set = d.task_sets.at(t.task_set);
    const GroundedAction* action = t.schema < r.actions.size() ? &r.actions[t.schema] : nullptr;
    json args = json::array();
    for (model::ObjectIndex o : t.binding)
      args.push_back(o < set.objects.size() ? d.nameOf(set.objects[o].name) : "?");
    auto atoms = [&](const State& s) {
      json a = json::array();
      for (const Atom& atom : s.atoms()) a.push_back(atomText(d, set, atom));
      return a;
    };
    json errors = json::object();
    for (const auto& [name, value] : t.result.errors) errors[name] = value;
    json line{{"trial", t.id},
              {"action", action ? d.nameOf(action->schema.decl.name) : "?"},
              {"args", args},
              {"purpose", t.purpose},
              {"policy", t.policy == model::kNone ? "" : d.nameOf(d.policies.at(t.policy).name)},
              {"hyperparameters", t.hyperparameters},
              {"seed", t.seed},
              {"realized", t.result.realized},
              {"policy_succeeded", t.result.policy_succeeded},
              {"failure_reason", t.result.failure_reason},
              {"errors", errors},
              {"start", atoms(t.result.start)},
              {"end", atoms(t.result.end)},
              {"simulated_seconds", t.result.simulated_seconds},
              {"wall_seconds", t.result.wall_seconds},
              {"integrator_attempts", t.result.integrator_attempts},
              {"peak_integrator_rate", t.result.peak_integrator_rate}};
    if (!t.result.realized) line["problems"] = t.result.problems;
    // While the policy ran: s after it started at which an atom first read false / true.
    auto times = [&](const std::vector<std::pair<Atom, double>>& v) {
      json o = json::object();
      for (const auto& [atom, time] : v) o[atomText(d, set, atom)] = time;
      return o;
    };
    if (!t.result.first_false.empty()) line["first_false"] = times(t.result.first_false);
    if (!t.result.first_true.empty()) line["first_true"] = times(t.result.first_true);
    out += line.dump() + "\n";
  }
  return out;
}

std::string reportJson(const GroundResult& r, const GroundOptions& options,
                       const ReportOptions& report) {
  const model::Domain& d = domainOf(r);
  json j;
  j["domain"] = d.name.valid() ? d.nameOf(d.name) : "";
  j["complete"] = r.complete;
  j["consistent"] = r.consistent;
  j["stopped_by"] = r.stopped_by;
  j["seed"] = options.seed;
  j["feedback_cycles"] = r.feedback_cycles;
  j["candidates_proposed"] = r.candidates_proposed;
  j["candidates_verified"] = r.candidates_verified;
  j["model_space_log2"] = r.model_space_log2;
  j["trials"] = r.trials;
  if (report.timings) j["seconds"] = r.seconds;
  j["asr"] = r.asr();
  json sets = json::array();
  for (const TaskSetMetrics& m : taskSetMetrics(r))
    sets.push_back({{"name", m.name}, {"tasks", m.tasks}, {"planned", m.planned},
                    {"asr", m.asr()}, {"csr", m.csr()}});
  j["task_sets"] = sets;
  json actions = json::array();
  for (const GroundedAction& a : r.actions) {
    json per = json::object();
    for (const auto& [policy, st] : a.per_policy)
      per[policy] = {{"trials", st.trials}, {"applicable", st.applicable},
                     {"consistent", st.consistent}};
    actions.push_back({{"name", d.nameOf(a.schema.decl.name)},
                       {"status", actionStatusName(a.status)},
                       {"model", modelText(d, a.schema.decl, a.model)},
                       {"policy", a.policy == model::kNone ? "" : d.nameOf(d.policies[a.policy].name)},
                       {"hyperparameters", a.hyperparameters},
                       {"trials", a.stats.trials},
                       {"applicable", a.stats.applicable},
                       {"consistent", a.stats.consistent},
                       {"policy_failures", a.stats.policy_failures},
                       {"success_rate", a.stats.rate()},
                       {"from_cache", a.from_cache},
                       {"per_policy", per},
                       {"note", a.note}});
  }
  j["actions"] = actions;
  json refinements = json::array();
  for (const Refinement& ref : r.refinements)
    refinements.push_back({{"action", ref.action}, {"kind", ref.kind}, {"change", ref.change},
                           {"evidence", ref.evidence}, {"cycle", ref.cycle}});
  j["refinements"] = refinements;
  json tasks = json::array();
  for (const TaskOutcome& t : r.tasks)
    tasks.push_back({{"name", t.name}, {"planned", t.planned}, {"plan", t.plan},
                     {"missing", t.missing}});
  j["tasks"] = tasks;
  j["notes"] = r.notes;
  return j.dump(2) + "\n";
}

}  // namespace btgc::ground
