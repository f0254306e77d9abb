#include "compiler/ground/verifier.h"

#include <algorithm>
#include <map>

#include "compiler/ground/start_states.h"

namespace btgc::ground {

using model::Literal;
using model::ObjectIndex;
using model::Term;

namespace {

constexpr std::size_t kBatch = 4;

double errorSum(const TrialResult& r) {
  double e = 0;
  for (const auto& [name, value] : r.errors) e += value;
  return e;
}

}  // namespace

std::vector<JudgedTrial> judgeTrials(const GroundingContext& ctx, std::uint32_t schema,
                                     const ActionModel& model,
                                     const std::vector<std::size_t>& trial_ids) {
  std::vector<JudgedTrial> out;
  const model::ActionSchema& decl = ctx.schemas.at(schema).schema.decl;
  for (std::size_t id : trial_ids) {
    const TrialRecord& r = ctx.log.at(id);
    out.push_back({&r, judge(ctx.domain, decl, model, r, ctx.vocabulary)});
  }
  return out;
}

std::vector<StaleBelief> staleBeliefs(const GroundingContext& ctx, std::uint32_t schema,
                                      const ActionModel& model,
                                      const std::vector<JudgedTrial>& judged) {
  const model::ActionSchema& decl = ctx.schemas.at(schema).schema.decl;
  struct Count {
    std::size_t deleted = 0, opportunities = 0;
    std::string example;
    Literal pattern;
  };
  std::map<std::string, Count> counts;
  auto patternOf = [&](const Atom& a, const std::vector<ObjectIndex>& binding)
      -> std::optional<Literal> {
    const model::Predicate& pred = ctx.domain.predicates.at(a.predicate);
    Literal p;
    p.predicate = a.predicate;
    bool bound = false;
    for (std::size_t i = 0; i < a.args.size(); ++i) {
      auto it = std::find(binding.begin(), binding.end(), a.args[i]);
      if (it != binding.end() &&
          ctx.domain.isSubtype(decl.params[it - binding.begin()].type.object_type,
                               pred.params[i].type.object_type)) {
        p.args.push_back(Term{Term::Kind::Param, static_cast<std::uint32_t>(it - binding.begin()), {}});
        bound = true;
      } else {
        p.args.push_back(Term{Term::Kind::Wildcard, 0, {}});
      }
    }
    if (!bound) return std::nullopt;
    return p;
  };
  for (const JudgedTrial& j : judged) {
    if (!j.verdict.consistent) continue;
    const model::TaskSet& set = ctx.taskSet(j.record->task_set);
    std::map<std::string, bool> seen_here;
    for (const Atom& a : j.verdict.undeclared_deletes) {
      std::optional<Literal> p = patternOf(a, j.record->binding);
      if (!p) continue;
      std::string key = literalText(ctx.domain, decl, *p);
      if (seen_here[key]) continue;
      seen_here[key] = true;
      Count& c = counts[key];
      c.pattern = *p;
      ++c.deleted;
      if (c.example.empty()) c.example = atomText(ctx.domain, set, a);
    }
    // Opportunities: the pattern matched an atom at the start (whether or not it was deleted).
    for (auto& [key, c] : counts) {
      if (seen_here.count(key)) {
        ++c.opportunities;
        continue;
      }
      for (const Atom& a : j.record->result.start.atoms())
        if (matches(c.pattern, a, j.record->binding, ctx.domain, set)) {
          ++c.opportunities;
          break;
        }
    }
  }
  std::vector<StaleBelief> out;
  for (auto& [key, c] : counts) {
    if (c.deleted < 2 || c.deleted * 10 < c.opportunities * 6) continue;
    if (contains(model.del, c.pattern)) continue;
    out.push_back({c.pattern, c.deleted, c.opportunities, c.example});
  }
  return out;
}

VerificationOutcome verify(GroundingContext& ctx, std::uint32_t schema, const ActionModel& model) {
  VerificationOutcome out;
  SchemaState& s = ctx.schemas.at(schema);
  const GroundOptions& opt = ctx.options;
  if (s.schema.decl.policies.empty()) {
    out.why = "the action lists no policy template";
    return out;
  }
  for (model::PolicyId policy : s.schema.decl.policies) {
    out.policy = policy;
    std::optional<std::vector<double>> incumbent;
    std::vector<std::size_t> own;  // this template's trials in this verification
    std::size_t n = 0;
    bool no_start = false;
    while (n < opt.max_trials && !ctx.stopRequested()) {
      std::size_t batch = std::min(kBatch, opt.max_trials - n);
      StartQuery q;
      q.schema = schema;
      q.holds = model.pre;
      q.count = batch;
      std::vector<Start> starts = chooseStarts(ctx, q, ctx.rng);
      if (starts.empty()) {
        no_start = true;
        break;
      }
      bool first_batch = ctx.sampler.evaluations(schema, policy) == 0;
      std::vector<TrialPlan> plans;
      for (const Start& st : starts) {
        TrialPlan p;
        p.schema = schema;
        p.task_set = st.task_set;
        p.binding = st.binding;
        p.policy = policy;
        if (incumbent) p.hyperparameters = *incumbent;
        else if (first_batch && opt.use_execution_contexts)
          p.hyperparameters = ctx.sampler.incumbent(schema, policy);  // the defaults
        else p.hyperparameters = ctx.sampler.sample(schema, policy, ctx.rng);
        p.start = st.literals;
        p.randomize_others = st.randomize_others;
        p.purpose = incumbent ? "confirm" : "sample";
        plans.push_back(std::move(p));
      }
      std::vector<std::size_t> ids = ctx.run(plans);
      n += ids.size();
      for (const JudgedTrial& j : judgeTrials(ctx, schema, model, ids)) {
        const TrialResult& r = j.record->result;
        own.push_back(j.record->id);
        out.trials.push_back(j.record->id);
        if (!r.realized || !j.verdict.applicable) continue;
        ctx.sampler.feedback(schema, policy, j.record->hyperparameters,
                             trialScore(j.verdict.consistent, r.policy_succeeded, errorSum(r)));
        if (j.verdict.consistent) {
          ++ctx.consistent_trials;
          if (!incumbent) incumbent = j.record->hyperparameters;
        }
      }
      if (!incumbent) continue;
      // The incumbent's record so far.
      std::size_t applicable = 0, consistent = 0;
      for (const JudgedTrial& j : judgeTrials(ctx, schema, model, own)) {
        if (j.record->hyperparameters != *incumbent || !j.verdict.applicable) continue;
        ++applicable;
        consistent += j.verdict.consistent ? 1 : 0;
      }
      out.applicable = applicable;
      out.consistent = consistent;
      out.hyperparameters = *incumbent;
      bool enough = consistent >= opt.confirmations;
      bool reliable = applicable > 0 && double(consistent) >= opt.min_success_rate * double(applicable);
      if (enough && reliable) {
        std::vector<StaleBelief> stale = staleBeliefs(ctx, schema, model, judgeTrials(ctx, schema, model, own));
        if (!stale.empty()) {
          out.why = "the policy also makes " + stale.front().example + " false (" +
                    std::to_string(stale.front().deleted) + "/" +
                    std::to_string(stale.front().opportunities) +
                    " trials), which the model keeps believing";
          return out;
        }
        out.verified = true;
        return out;
      }
      // Hopeless: even if every remaining trial succeeded the rate would stay too low.
      std::size_t remaining = opt.max_trials - n;
      if (double(consistent + remaining) < opt.min_success_rate * double(applicable + remaining))
        break;
    }
    if (no_start && own.empty()) {
      out.why = "no start state where the precondition holds could be found or set up";
      continue;
    }
    if (out.why.empty() || incumbent)
      out.why = incumbent ? "consistent in only " + std::to_string(out.consistent) + " of " +
                                std::to_string(out.applicable) + " trials"
                          : "no trial ended consistent with the model";
  }
  return out;
}

}  // namespace btgc::ground
