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
        std::vector<JudgedTrial> judged = judgeTrials(ctx, schema, model, own);
        // A failure that a literal of the start explains is systematic, however rare.
        if (consistent < applicable) {
          std::vector<JudgedTrial> with_incumbent;
          for (const JudgedTrial& j : judged)
            if (j.record->hyperparameters == *incumbent) with_incumbent.push_back(j);
          std::vector<PreconditionEvidence> missing =
              missingPreconditions(ctx, schema, model, with_incumbent);
          if (!missing.empty()) {
            out.why = "inconsistent in " + std::to_string(applicable - consistent) + " of " +
                      std::to_string(applicable) + " trials: " + missing.front().evidence;
            return out;
          }
        }
        // However well the incumbent did: all of the schema's trials judge an effect's condition
        // (its picks may all have been of objects standing alone).
        std::vector<ConditionalEffect> conditional = conditionalEffects(ctx, schema, model);
        if (!conditional.empty()) {
          out.why = conditional.front().evidence;
          return out;
        }
        std::vector<StaleBelief> stale = staleBeliefs(ctx, schema, model, judged);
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
