#include "compiler/ground/refiner.h"

#include <algorithm>
#include <map>

#include "compiler/ground/contrast.h"

namespace btgc::ground {

using model::Literal;
using model::Term;

namespace {

// The trials the refinement reasons about, judged against `model`: this template's with the
// incumbent hyperparameters when there is one (so that a bad setting is not mistaken for a
// missing precondition). When fewer than two of those are consistent, every setting's trials
// count (*pooled): a literal must then hold at the start of each consistent one, whatever its
// setting, and the literals must explain every failure (PutIn's one consistent trial with the
// incumbent setting, beside four with others, all from open containers, and five failures from
// closed ones).
std::vector<JudgedTrial> policyTrials(const GroundingContext& ctx, std::uint32_t schema,
                                      const ActionModel& model, model::PolicyId policy) {
  std::vector<std::size_t> ids;
  for (std::size_t id : ctx.schemas[schema].trials) {
    const TrialRecord& r = ctx.log[id];
    if (r.policy == policy && r.result.realized) ids.push_back(id);
  }
  return judgeTrials(ctx, schema, model, ids);
}

std::vector<JudgedTrial> evidenceTrials(const GroundingContext& ctx, std::uint32_t schema,
                                        const ActionModel& model,
                                        const VerificationOutcome& outcome, bool* pooled) {
  std::vector<JudgedTrial> judged = policyTrials(ctx, schema, model, outcome.policy);
  auto incumbent = [&](const JudgedTrial& j) {
    return outcome.hyperparameters.empty() || j.record->hyperparameters == outcome.hyperparameters;
  };
  const auto consistent = std::count_if(judged.begin(), judged.end(), [&](const JudgedTrial& j) {
    return incumbent(j) && j.verdict.applicable && j.verdict.consistent;
  });
  judged.erase(std::remove_if(judged.begin(), judged.end(),
                              [&](const JudgedTrial& j) {
                                return !incumbent(j) && consistent >= 2;
                              }),
               judged.end());
  *pooled = consistent < 2 && !outcome.hyperparameters.empty();
  return judged;
}

std::string mostCommonReason(const std::vector<JudgedTrial>& judged) {
  std::map<std::string, std::size_t> reasons;
  for (const JudgedTrial& j : judged)
    if (!j.record->result.policy_succeeded) ++reasons[j.record->result.failure_reason];
  std::string best;
  std::size_t n = 0;
  for (const auto& [reason, count] : reasons)
    if (count > n) {
      best = reason;
      n = count;
    }
  return best;
}

}  // namespace

RefinementProposal refine(const GroundingContext& ctx, std::uint32_t schema,
                          const ActionModel& model, const VerificationOutcome& outcome) {
  RefinementProposal out;
  const SchemaState& s = ctx.schemas.at(schema);
  const model::ActionSchema& decl = s.schema.decl;
  const std::string action = s.schema.name(ctx.domain);
  bool pooled = false;
  std::vector<JudgedTrial> judged = evidenceTrials(ctx, schema, model, outcome, &pooled);
  std::vector<const JudgedTrial*> good, bad;
  for (const JudgedTrial& j : judged) {
    if (!j.verdict.applicable) continue;
    (j.verdict.consistent ? good : bad).push_back(&j);
  }
  auto change = [&](std::string kind, std::string what, std::string evidence) {
    out.changes.push_back({action, std::move(kind), std::move(what), std::move(evidence), ctx.cycle});
  };
  std::string lifted_head = ctx.domain.nameOf(decl.name) + "(";
  for (std::size_t i = 0; i < decl.params.size(); ++i)
    lifted_head += (i ? ", " : "") + ctx.domain.nameOf(decl.params[i].name);
  lifted_head += ")";

  if (good.empty() && bad.empty()) {
    out.why = "no trial started where the precondition holds";
    return out;
  }

  ActionModel next = model;
  // ---- stale beliefs: declared after the fact, they never break a consistent trial. What a
  // policy deletes does not hang on its setting: every consistent trial of it counts, as in
  // the verification that rejected the model for one.
  if (!good.empty()) {
    for (const StaleBelief& b :
         staleBeliefs(ctx, schema, model, policyTrials(ctx, schema, model, outcome.policy))) {
      next.del.push_back(b.pattern);
      change("added stale delete", literalText(ctx.domain, decl, b.pattern),
             lifted_head + " made " + b.example + " false in " + fraction(b.deleted, b.opportunities) +
                 " consistent trials where it held at the start, but the model kept believing it");
    }
  }

  // ---- missing preconditions: contrast the starts of consistent and inconsistent trials
  std::vector<PreconditionEvidence> missing =
      missingPreconditions(ctx, schema, next, judged, pooled);
  if (missing.empty() && !good.empty())
    missing = typedPreconditions(ctx, schema, next, judged, pooled);
  for (const PreconditionEvidence& p : missing) {
    next.pre.push_back(p.literal);
    change("added precondition", literalText(ctx.domain, decl, p.literal), p.evidence);
  }

  // ---- conditional effects: when no literal over the parameters explains the failures, an
  // object the action does not bind may (an add effect that needs it absent is not promised)
  if (missing.empty())
    for (const ConditionalEffect& c : conditionalEffects(ctx, schema, next)) {
      erase(next.add, c.add);
      change("removed add effect", literalText(ctx.domain, decl, c.add), c.evidence);
    }

  // ---- a precondition the policy itself breaks while it runs: no model of this policy with it
  // runs in a reactive tree, and without it the policy meets starts it fails from
  if (good.empty()) {
    std::size_t interrupted = 0;
    std::string example;
    std::optional<Literal> broken;  // the lifted precondition of the first interruption
    for (const JudgedTrial* j : bad)
      if (!j->verdict.interrupted.empty()) {
        ++interrupted;
        if (!example.empty()) continue;
        const model::TaskSet& set = ctx.taskSet(j->record->task_set);
        example = atomText(ctx.domain, set, j->verdict.interrupted.front());
        for (const Literal& l : next.pre)
          if (groundLiteral(l, j->record->binding, ctx.domain, set) == j->verdict.interrupted.front())
            broken = l;
      }
    // A precondition induced from the trials (a hole) goes instead: the contrast then looks
    // for one the tree can keep watching (not IsOpen(c) for IsClosed(c)). A written one stays.
    if (interrupted * 2 > bad.size() && broken && decl.pre.hole) {
      erase(next.pre, *broken);
      change("removed precondition", literalText(ctx.domain, decl, *broken),
             "the policy made " + example + " false while it ran, before its effects held, in " +
                 fraction(interrupted, bad.size()) +
                 " trials: a reactive tree re-checks preconditions every tick and halts it there");
      out.model = next;
      return out;
    }
    if (interrupted * 2 > bad.size()) {
      out.infeasible = true;
      out.why = "the policy made a precondition false while it ran, before its effects held, in " +
                fraction(interrupted, bad.size()) + " trials (" + example +
                "): a reactive tree re-checks preconditions every tick and halts it there";
      return out;
    }
  }

  // ---- wrong effects: nothing was ever consistent, but the policy did run through (and no
  // missing precondition explains the failures)
  if (good.empty() && missing.empty()) {
    std::vector<const JudgedTrial*> ran;
    for (const JudgedTrial* j : bad)
      if (j->record->result.policy_succeeded) ran.push_back(j);
    if (ran.empty()) {
      out.infeasible = true;
      out.why = "the policy failed in all " + std::to_string(bad.size()) +
                " trials started where the precondition holds: " + mostCommonReason(judged);
      return out;
    }
    const LiteralSpace& space = s.space;
    std::vector<LiftedTrial> lifted;
    for (const JudgedTrial* j : ran)
      lifted.push_back(lift(ctx.domain, decl, space, *j->record, ctx.relevance()));
    for (std::size_t l = 0; l < space.literals.size(); ++l) {
      std::size_t end_true = 0, made_true = 0, made_false = 0, end_false = 0;
      for (const LiftedTrial& t : lifted) {
        end_true += t.end[l];
        end_false += !t.end[l];
        made_true += !t.start[l] && t.end[l];
        made_false += t.start[l] && !t.end[l];
      }
      const Literal& lit = space.literals[l];
      std::string text = literalText(ctx.domain, decl, lit);
      const std::size_t n = lifted.size();
      if (contains(next.add, lit) && end_true * 2 < n) {
        erase(next.add, lit);
        change("removed add effect", text,
               text + " was true at the end of only " + fraction(end_true, n) +
                   " trials in which the policy ran through");
      } else if (!contains(next.add, lit) && made_true > 0 && end_true * 10 >= n * 9) {
        next.add.push_back(lit);
        change("added add effect", text,
               "the policy made " + text + " true in " + fraction(made_true, n) +
                   " trials and it held at the end of " + fraction(end_true, n));
      }
      if (contains(next.del, lit) && end_false * 2 < n) {
        erase(next.del, lit);
        change("removed delete", text,
               text + " was still true at the end of " + fraction(n - end_false, n) + " trials");
      } else if (!contains(next.del, lit) && made_false > 0 && end_false * 10 >= n * 9 &&
                 contains(next.pre, lit)) {
        next.del.push_back(lit);
        change("added delete", text,
               "the policy made " + text + " false in " + fraction(made_false, n) + " trials");
      }
    }
  }

  canonicalize(next);
  if (next == model || out.changes.empty()) {
    out.why = good.empty() ? "no trial ended consistent and no change to the model explains why"
                           : "consistent in " + fraction(good.size(), good.size() + bad.size()) +
                                 " trials and no literal over the parameters separates the "
                                 "consistent from the inconsistent ones";
    out.changes.clear();
    return out;
  }
  if (next.add.empty() && next.del.empty()) {
    out.infeasible = true;
    out.why = "the policy changes none of the action's literals";
    out.changes.clear();
    return out;
  }
  out.model = next;
  return out;
}

}  // namespace btgc::ground
