// The CABTO loop (Alg. 2): propose -> plan with the candidates -> verify each candidate with
// trials -> refine the ones no policy matched -> plan with the verified actions -> repeat with
// the planning contexts of the tasks that still fail.
#include "compiler/ground/ground.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "compiler/ground/cache.h"
#include "compiler/ground/completeness.h"
#include "compiler/ground/consistency.h"
#include "compiler/ground/grounding_context.h"
#include "compiler/ground/llm_proposer.h"
#include "compiler/ground/planned_states.h"
#include "compiler/ground/proposer.h"
#include "compiler/ground/verifier.h"

namespace btgc::ground {

const char* actionStatusName(ActionStatus status) {
  switch (status) {
    case ActionStatus::Verified: return "verified";
    case ActionStatus::Unverified: return "unverified";
    case ActionStatus::Infeasible: return "infeasible";
    case ActionStatus::Unused: return "unused";
  }
  return "?";
}

double GroundResult::asr() const {
  if (tasks.empty()) return 0;
  std::size_t planned = 0;
  for (const TaskOutcome& t : tasks) planned += t.planned;
  return double(planned) / double(tasks.size());
}

namespace {

TrialStats statsOf(const GroundingContext& ctx, std::uint32_t schema, const ActionModel& model,
                   model::PolicyId policy) {
  TrialStats st;
  std::vector<std::size_t> ids;
  for (std::size_t id : ctx.schemas[schema].trials)
    if (policy == model::kNone || ctx.log[id].policy == policy) ids.push_back(id);
  for (const JudgedTrial& j : judgeTrials(ctx, schema, model, ids)) {
    ++st.trials;
    const TrialResult& r = j.record->result;
    if (!r.realized) {
      if (st.unrealized++ == 0 && !r.problems.empty()) st.unrealized_problem = r.problems.front();
      continue;
    }
    if (!r.policy_succeeded) ++st.policy_failures;
    if (!j.verdict.applicable) continue;
    ++st.applicable;
    st.consistent += j.verdict.consistent;
  }
  return st;
}

// The declared initial state as the world has it: differences are reported, not fatal.
void senseInitialStates(GroundingContext& ctx) {
  for (std::uint32_t t = 0; t < ctx.domain.task_sets.size(); ++t) {
    const model::TaskSet& set = ctx.taskSet(t);
    TrialRequest r;
    r.task_set = t;
    r.action = "sense the initial state";
    r.randomize_others = false;  // and nothing forced false: the world shows what it has
    State declared = initialState(set);
    for (const Atom& a : declared.atoms())
      if (ctx.observable[a.predicate]) r.start.push_back(toLiteral(a));
    r.seed = ctx.options.seed;
    TrialResult result;
    try {
      result = ctx.runner.run(r);
    } catch (const std::exception& e) {
      result.problems.push_back(e.what());
    }
    std::string name = ctx.domain.nameOf(set.name);
    if (!result.realized) {
      std::string why = result.problems.empty() ? "" : ": " + result.problems.front();
      ctx.notes.push_back("task set " + name + ": the declared initial state could not be set up in the world" + why);
      continue;
    }
    State sensed = ctx.relevantPart(t, result.start);
    State wanted = declared.filtered([&](model::PredicateId p) { return ctx.observable[p] && ctx.vocabulary[p]; });
    // What the author does not mention, the world says: atoms of a kind the init never states
    // (a predicate it does not use, or one it uses only over other types of objects, such as
    // InReach over tables but not over the cups on them) complete the init as sensed.
    std::set<std::vector<model::TypeId>> kinds;  // predicate, then the objects' types
    auto kindOf = [&](const Atom& a) {
      std::vector<model::TypeId> k{a.predicate};
      for (model::ObjectIndex o : a.args) k.push_back(set.objects[o].type);
      return k;
    };
    for (const model::GroundLiteral& l : set.init)
      if (!l.negated) kinds.insert(kindOf(toAtom(l)));
    std::vector<bool> in_goal(ctx.domain.predicates.size(), false);
    for (const model::Task& task : set.tasks)
      for (const model::GroundLiteral& l : task.goal) in_goal[l.predicate] = true;
    auto list = [&](const std::vector<std::string>& atoms, const std::string& what) {
      if (atoms.empty()) return;
      std::string text;
      for (std::size_t i = 0; i < atoms.size() && i < 4; ++i) text += (i ? ", " : "") + atoms[i];
      if (atoms.size() > 4) text += " and " + std::to_string(atoms.size() - 4) + " more";
      ctx.notes.push_back("task set " + name + ": " + what + ": " + text);
    };
    std::vector<std::string> missing, extra;
    for (const Atom& a : wanted.atoms())
      if (!sensed.holds(a)) missing.push_back(atomText(ctx.domain, set, a));
    for (const Atom& a : sensed.atoms())
      if (!wanted.holds(a) && kinds.count(kindOf(a)))
        extra.push_back(atomText(ctx.domain, set, a));
    list(missing, "init declares atoms the world senses false");
    list(extra, "the world senses atoms init does not declare (planning keeps the declared init)");
    // A predicate the author mentions counts too where its models may use the atom (relevance):
    // Storage's written PutIn speaks of InReach(r, s) for any surface, so a refined model may
    // need InReach(left_franka, center_big_box), which init, stating reach of tables only, would
    // otherwise make false for every plan.
    for (const Atom& a : result.start.atoms())
      if (ctx.observable[a.predicate] && !in_goal[a.predicate] && !kinds.count(kindOf(a)) &&
          (!ctx.declared[a.predicate] || ctx.relevant(t, a)))
        ctx.sensed_init[t].push_back(a);
    for (const Atom& a : ctx.sensed_init[t]) ctx.domain.task_sets[t].init.push_back(toLiteral(a));
    // Trials start from the initial state as sensed (a complete arrangement), not as declared.
    for (PoolState& p : ctx.pool)
      if (p.task_set == t && p.origin == "init") {
        p.state = result.start;
        p.origin = "init (sensed)";
        p.sensed = true;
      }
  }
}

void restoreFromCache(GroundingContext& ctx, VerifiedCache* cache) {
  for (std::uint32_t i = 0; i < ctx.schemas.size(); ++i) {
    SchemaState& s = ctx.schemas[i];
    s.cache_key = cacheKey(ctx, i);
    if (!cache) continue;
    std::optional<CachedAction> hit = cache->find(s.cache_key, ctx.domain, s.schema);
    if (!hit) {
      ++cache->misses;
      continue;
    }
    ++cache->hits;
    if (s.schema.derived && hit->params.size() == s.schema.decl.params.size() + 1) {
      s.schema.decl.params = hit->params;
      s.schema.extensions = 1;
      ctx.refresh(i);
    } else if (hit->params.size() != s.schema.decl.params.size()) {
      continue;
    }
    s.verified = hit->verified;
    s.proposed.push_back(ctx.text(i, hit->verified.model));
    ++ctx.candidates_verified;
  }
}

void storeInCache(GroundingContext& ctx, VerifiedCache* cache, std::uint32_t schema) {
  if (!cache) return;
  SchemaState& s = ctx.schemas[schema];
  if (!s.verified || s.verified->from_cache) return;
  CachedAction a;
  a.params = s.schema.decl.params;
  a.verified = *s.verified;
  a.stats = statsOf(ctx, schema, s.verified->model, s.verified->policy);
  cache->put(s.cache_key, ctx.domain, s.schema, a);
}

// --trace: one line per trial of a verification, so that a rejected model can be read trial by
// trial (what held at the start, what the policy changed, what the model expected).
void traceTrials(const GroundingContext& ctx, std::uint32_t schema, const ActionModel& model,
                 const VerificationOutcome& outcome) {
  if (!ctx.trace_sink) return;
  const SchemaState& s = ctx.schemas[schema];
  for (std::size_t id : outcome.trials) {
    const TrialRecord& r = ctx.log[id];
    const model::TaskSet& set = ctx.domain.task_sets[r.task_set];
    std::string line = "  trial " + std::to_string(id) + " (";
    for (std::size_t i = 0; i < r.binding.size(); ++i)
      line += (i ? ", " : "") + ctx.domain.nameOf(set.objects[r.binding[i]].name);
    line += "): ";
    if (!r.result.realized) {
      ctx.trace(line + "not set up: " +
                (r.result.problems.empty() ? std::string("?") : r.result.problems.front()));
      continue;
    }
    TrialVerdict v = judge(ctx.domain, s.schema.decl, model, r, ctx.relevance());
    line += v.consistent ? "consistent" : v.applicable ? "INCONSISTENT" : "not applicable";
    if (!r.result.policy_succeeded) line += " (policy failed: " + r.result.failure_reason + ")";
    line += "; start " + stateText(ctx.domain, set, ctx.relevantPart(r.task_set, r.result.start));
    std::string changes;
    for (const Atom& a : r.result.end.atoms())
      if (!r.result.start.holds(a) && ctx.relevant(r.task_set, a))
        changes += (changes.empty() ? "" : ", ") + ("+" + atomText(ctx.domain, set, a));
    for (const Atom& a : r.result.start.atoms())
      if (!r.result.end.holds(a) && ctx.relevant(r.task_set, a))
        changes += (changes.empty() ? "" : ", ") + ("-" + atomText(ctx.domain, set, a));
    ctx.trace(line + "; changed " + (changes.empty() ? "nothing" : changes));
  }
}

// Phase 2 and 3 for every candidate: policy sampling, and refinement when it fails.
void verifyCandidates(GroundingContext& ctx, ModelProposer& proposer, VerifiedCache* cache) {
  for (std::uint32_t i = 0; i < ctx.schemas.size() && !ctx.stopRequested(); ++i) {
    SchemaState& s = ctx.schemas[i];
    while (s.candidate && !ctx.stopRequested()) {
      ActionModel m = *s.candidate;
      if (s.verified && s.verified->model == m) {
        s.candidate.reset();
        break;
      }
      ctx.report("sample", s.schema.name(ctx.domain) + ": " + ctx.text(i, m));
      VerificationOutcome out = verify(ctx, i, m);
      ctx.trace("verify " + s.schema.name(ctx.domain) + ": " + ctx.text(i, m) + " -> " +
                (out.verified ? "verified" : "rejected: " + out.why));
      traceTrials(ctx, i, m, out);
      if (out.verified) {
        std::optional<Verified> previous = s.verified;
        s.verified = Verified{m, out.policy, out.hyperparameters, false};
        s.candidate.reset();
        if (previous) {  // a replacement must not plan fewer tasks than the model it replaces
          std::size_t with_new = planAll(ctx, ModelSet::Verified).solved;
          std::swap(s.verified, previous);
          std::size_t with_old = planAll(ctx, ModelSet::Verified).solved;
          if (with_new >= with_old) std::swap(s.verified, previous);
        }
        ++ctx.candidates_verified;
        storeInCache(ctx, cache, i);
        break;
      }
      s.rejected.push_back(ctx.text(i, m));
      s.note = out.why;
      if (ctx.stopRequested()) break;
      if (s.refinements >= ctx.options.max_refinements) {
        ctx.trace("refine " + s.schema.name(ctx.domain) + ": not again, its " +
                  std::to_string(s.refinements) + " refinements are used up");
        s.candidate.reset();
        for (model::Literal& l : s.required_add) s.refused_add.push_back(l);
        s.required_add.clear();
        break;
      }
      ++s.refinements;
      ctx.report("refine", s.schema.name(ctx.domain) + ": " + out.why);
      RefinementProposal r = proposer.refine(ctx, i, m, out);
      for (const Refinement& c : r.changes)
        ctx.trace("refine " + c.action + ": " + c.kind + " " + c.change + " (" + c.evidence + ")");
      if (r.model && ctx.propose(i, *r.model, "refined")) {
        for (Refinement& c : r.changes) {
          if (c.kind == "added stale delete")
            for (const model::Literal& d : r.model->del)
              if (literalText(ctx.domain, ctx.schemas[i].schema.decl, d) == c.change &&
                  !contains(ctx.schemas[i].stale_deletes, d))
                ctx.schemas[i].stale_deletes.push_back(d);
          ctx.refinements.push_back(std::move(c));
        }
        continue;
      }
      s.candidate.reset();
      if (!r.why.empty()) s.note = r.why;
      if (r.infeasible && !s.verified) s.infeasible = true;
      // What planning asked this action to add, no policy does: do not ask again.
      for (model::Literal& l : s.required_add) s.refused_add.push_back(l);
      s.required_add.clear();
    }
  }
}

// The grounded file checks into result.domain, whose actions are the verified models as
// written: cache them under that file's keys too, so that grounding it again finds every
// action verified and runs no trial.
void rememberGrounded(const GroundResult& result, TrialRunner& runner, const GroundOptions& options,
                      VerifiedCache* cache) {
  if (!cache || !result.domain) return;
  GroundingContext again(*result.domain, runner, options, nullptr);
  for (std::uint32_t i = 0; i < again.schemas.size(); ++i) {
    const Schema& schema = again.schemas[i].schema;
    for (const GroundedAction& a : result.actions) {
      if (a.status != ActionStatus::Verified || a.schema.name(*result.domain) != schema.name(*result.domain))
        continue;
      CachedAction entry;
      entry.params = schema.decl.params;
      entry.verified = Verified{a.model, a.policy, a.hyperparameters, false};
      entry.stats = a.stats;
      cache->put(cacheKey(again, i), *result.domain, schema, entry);
    }
  }
}

}  // namespace

GroundResult Ground(const model::Domain& domain, TrialRunner& runner, const GroundOptions& options,
                    ProgressSink* progress, VerifiedCache* cache) {
  GroundingContext ctx(domain, runner, options, progress);
  ctx.trace_sink = options.trace;
  std::unique_ptr<ModelProposer> proposer = options.proposer == ProposerKind::Llm
                                                ? makeLlmProposer(options.llm)
                                                : makeContextualProposer();
  restoreFromCache(ctx, cache);
  ctx.report("sense", "initial states");
  senseInitialStates(ctx);

  GroundResult result;
  std::optional<PlanCheck> last;  // the planning contexts of the previous cycle
  PlanCheck final_check;
  for (ctx.cycle = 0;; ++ctx.cycle) {
    const std::size_t verified_before = ctx.candidates_verified;
    const std::size_t proposed_before = ctx.candidates_proposed;
    addPlannedStates(ctx);  // where the verified actions lead: starts for the others' trials
    ctx.trace("cycle " + std::to_string(ctx.cycle));
    // ---- phase 1: propose until the candidates plan every task (or nothing new comes)
    std::optional<PlanCheck> contexts;
    if (options.use_planning_contexts && last) contexts = last;
    for (int round = 0; round < 3 && !ctx.stopRequested(); ++round) {
      ctx.report("propose", "");
      std::size_t n = proposer->propose(ctx, contexts ? &*contexts : nullptr);
      ctx.report("plan", "with the candidates");
      PlanCheck with_candidates = planAll(ctx, ModelSet::WithCandidates);
      if (with_candidates.all() || n == 0) break;
      if (options.use_planning_contexts) contexts = std::move(with_candidates);
    }
    // ---- phases 2 and 3
    verifyCandidates(ctx, *proposer, cache);
    ctx.report("plan", "with the verified actions");
    final_check = planAll(ctx, ModelSet::Verified);
    if (final_check.all()) break;
    if (ctx.stopRequested()) {
      result.stopped_by = ctx.stopReason();
      break;
    }
    bool progressed = ctx.candidates_verified > verified_before ||
                      ctx.candidates_proposed > proposed_before;
    if (ctx.cycle >= options.max_feedback_cycles || (!progressed && ctx.cycle > 0)) {
      result.stopped_by = "exhausted";
      break;
    }
    last = final_check;
  }
  if (result.stopped_by.empty() && ctx.stopRequested() && !final_check.all())
    result.stopped_by = ctx.stopReason();

  // ---- the result
  std::shared_ptr<model::Domain> grounded = buildDomain(ctx, ModelSet::Verified);
  result.tasks = final_check.tasks;
  result.complete = final_check.all();
  result.interrupted = result.stopped_by == "budget" || result.stopped_by == "interrupt";
  result.feedback_cycles = ctx.cycle;
  result.candidates_proposed = ctx.candidates_proposed;
  result.candidates_verified = ctx.candidates_verified;
  result.trials = ctx.log.size();
  result.trial_log.assign(ctx.log.begin(), ctx.log.end());
  result.refinements = ctx.refinements;
  result.notes = ctx.notes;
  bool consistent = true;
  for (std::uint32_t i = 0; i < ctx.schemas.size(); ++i) {
    const SchemaState& s = ctx.schemas[i];
    GroundedAction a;
    a.schema = s.schema;
    a.cache_key = s.cache_key;
    a.note = s.note;
    result.model_space_log2 +=
        3.0 * double(s.space.literals.size()) + double(s.space.wildcards.size());
    if (s.verified) {
      a.status = ActionStatus::Verified;
      a.model = s.verified->model;
      a.policy = s.verified->policy;
      a.hyperparameters = s.verified->hyperparameters;
      a.from_cache = s.verified->from_cache;
      a.stats = a.from_cache ? TrialStats{} : statsOf(ctx, i, a.model, a.policy);
      if (a.from_cache && cache)
        if (auto hit = cache->find(s.cache_key, ctx.domain, s.schema)) a.stats = hit->stats;
      if (!a.from_cache && a.stats.applicable > 0 &&
          a.stats.rate() < options.min_success_rate * 0.5)
        consistent = false;
    } else {
      a.status = s.infeasible ? ActionStatus::Infeasible : ActionStatus::Unverified;
      if (s.candidate) a.model = *s.candidate;
      else if (!s.schema.hasHoles()) a.model = s.schema.given();
      a.stats = statsOf(ctx, i, a.model, model::kNone);
    }
    for (model::PolicyId p : s.schema.decl.policies)
      a.per_policy.push_back({ctx.domain.nameOf(ctx.domain.policies[p].name),
                              statsOf(ctx, i, a.model, p)});
    result.actions.push_back(std::move(a));
  }
  result.consistent = consistent;
  std::vector<bool> used(ctx.domain.predicates.size(), false);
  for (const GroundedAction& a : result.actions)
    if (a.status == ActionStatus::Verified)
      for (const auto* clause : {&a.model.pre, &a.model.add, &a.model.del})
        for (const model::Literal& l : *clause) used[l.predicate] = true;
  for (std::uint32_t t = 0; t < ctx.sensed_init.size(); ++t) {
    result.init_completions.emplace_back();
    for (const Atom& a : ctx.sensed_init[t])
      if (used[a.predicate]) result.init_completions.back().push_back(toLiteral(a));
    if (!result.init_completions.back().empty())
      result.notes.push_back("task set " + ctx.domain.nameOf(ctx.taskSet(t).name) + ": init completed with " +
                             std::to_string(result.init_completions.back().size()) +
                             " sensed atoms of kinds it does not state (the models use them)");
    // The grounded domain's init: as declared, and the completions its models need.
    std::vector<model::GroundLiteral>& init = grounded->task_sets[t].init;
    init.resize(init.size() - ctx.sensed_init[t].size());
    init.insert(init.end(), result.init_completions.back().begin(),
                result.init_completions.back().end());
  }
  result.domain = grounded;
  rememberGrounded(result, runner, options, cache);
  result.seconds = ctx.elapsed();
  ctx.report("done", result.complete ? "complete" : "incomplete");
  return result;
}

}  // namespace btgc::ground
