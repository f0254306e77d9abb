// The model the evidence supports, and the proposer's refinements of it (evidence_model.h).
#include "compiler/ground/evidence_model.h"

#include <algorithm>

#include "compiler/ground/contrast.h"
#include "compiler/ground/extension.h"
#include "compiler/ground/induce.h"
#include "compiler/ground/start_states.h"

namespace btgc::ground {

using model::GroundLiteral;
using model::Literal;
using model::ObjectIndex;
using model::Term;

// Whether the task sets' declared inits state atoms of this kind (the predicate, with objects
// whose types fit the literal's parameters): InReach(r, s) over tables is, InReach(r, x) over
// cups is not, when the author only says which tables an arm reaches.
bool declaredKind(const GroundingContext& ctx, const model::ActionSchema& decl,
                  const Literal& lit) {
  for (const model::TaskSet& set : ctx.domain.task_sets)
    for (const GroundLiteral& g : set.init) {
      if (g.predicate != lit.predicate || g.negated || !g.span.valid()) continue;
      bool fits = true;
      for (std::size_t k = 0; k < lit.args.size() && fits; ++k)
        fits = lit.args[k].kind == Term::Kind::Param &&
               ctx.domain.isSubtype(set.objects[g.args[k]].type,
                                    decl.params[lit.args[k].param].type.object_type);
      if (fits) return true;
    }
  return false;
}

// Safe-model learning keeps every literal that held at the start of every focus trial; drop
// those the rest of pre implies in every state the world has been seen in (Clear(x) when
// Holding(r, x) is required, InReach(r, x) when x rests on a reached s). Literals of a kind the
// author's init never states go first, then the rest; deleted atoms always stay (del ⊆ pre).
ActionModel withoutImpliedPreconditions(const GroundingContext& ctx, std::uint32_t schema,
                                        ActionModel m) {
  const model::ActionSchema& decl = ctx.schemas[schema].schema.decl;
  std::vector<std::pair<int, std::size_t>> order;  // (group, index in pre)
  for (std::size_t i = 0; i < m.pre.size(); ++i) {
    const Literal& l = m.pre[i];
    if (l.negated || contains(m.del, l)) continue;
    int group = !ctx.declared[l.predicate] ? 1 : declaredKind(ctx, decl, l) ? 2 : 0;
    order.push_back({group, i});
  }
  std::stable_sort(order.begin(), order.end());
  std::vector<bool> dropped(m.pre.size(), false);
  const std::size_t recent = ctx.pool.size() > 300 ? ctx.pool.size() - 300 : 0;
  for (const auto& [group, i] : order) {
    std::vector<Literal> rest;
    for (std::size_t j = 0; j < m.pre.size(); ++j)
      if (j != i && !dropped[j]) rest.push_back(m.pre[j]);
    bool implied = true, witnessed = false;
    for (std::size_t p = 0; p < ctx.pool.size() && implied; ++p) {
      if (p >= 1 && p < recent) continue;  // the init and the most recent states
      const PoolState& ps = ctx.pool[p];
      const model::TaskSet& set = ctx.taskSet(ps.task_set);
      for (const std::vector<ObjectIndex>& b : bindings(ctx.domain, set, decl)) {
        if (!holdsUnder(ctx.domain, set, ps.state, rest, b)) continue;
        witnessed = true;
        if (!holdsUnder(ctx.domain, set, ps.state, {m.pre[i]}, b)) {
          implied = false;
          break;
        }
      }
    }
    if (implied && witnessed) dropped[i] = true;
  }
  std::vector<Literal> kept;
  for (std::size_t j = 0; j < m.pre.size(); ++j)
    if (!dropped[j]) kept.push_back(m.pre[j]);
  m.pre = std::move(kept);
  return m;
}

// The model the evidence supports for a schema with holes, extending a derived schema by one
// parameter when every effect also touches an object the policy is not given.
std::optional<ActionModel> inducedModel(GroundingContext& ctx, std::uint32_t schema,
                                        const std::vector<Literal>& required, std::string* why) {
  SchemaState& s = ctx.schemas[schema];
  for (model::PolicyId policy : s.schema.decl.policies) {
    InductionOptions opt;
    opt.required_add = required;
    opt.relevant = ctx.relevance();
    if (ctx.trace_sink) {
      ctx.trace("induce " + s.schema.name(ctx.domain) + " from " +
                std::to_string(ctx.lifted(schema, policy).size()) + " trials");
      opt.trace = [&ctx](const std::string& line) { ctx.trace(line); };
    }
    Induction ind = induce(ctx.domain, s.schema, s.space, ctx.lifted(schema, policy), opt);
    if (ind.displaced) s.displaced = ind.displaced;
    if (ind.model && s.schema.extendable() && ind.extension) {
      ctx.extend(schema, ind.extension->pattern, ind.extension->added);
      ind = induce(ctx.domain, s.schema, s.space, ctx.lifted(schema, policy), opt);
    }
    if (!ind.model) {
      if (why) *why = ind.why;
      continue;
    }
    ActionModel m = *ind.model;
    if (s.schema.decl.del.hole) {  // a change on an unbound object: a stale delete with `_`
      for (const Pattern& p : ind.unbound_deletes)
        if (hasWildcard(p)) m.del.push_back(p);
      // What refinement found the policy deletes holds of this model too: induced from the
      // trials that placed x on top of s, Place learns `On(x, s)` again without the `Clear(s)`
      // its first model was refined with, and would be that rejected model once more.
      for (const Literal& d : s.stale_deletes)
        if (!contains(m.del, d)) m.del.push_back(d);
    }
    if (s.schema.decl.pre.hole) m = withoutImpliedPreconditions(ctx, schema, m);
    if (s.schema.decl.add.hole)  // safe learning promises only what held in every trial covered
      for (const ConditionalEffect& c : conditionalEffects(ctx, schema, m))
        erase(m.add, c.add);
    canonicalize(m);
    if (why) *why = "induced from " + std::to_string(ind.focus.size()) + " trials";
    return m;
  }
  return std::nullopt;
}

// No literal held in every consistent trial and separated the failures: the policy works in
// more than one kind of situation (picking from a table, and from inside a cabinet), which one
// precondition cannot say. The literal that keeps the most consistent trials while no failure
// starts where it holds narrows the model to one of them; the others become starts where the
// action does not apply, not failures. Planning contexts ask for the rest later. A literal the
// schema was relaxed from is not one: trials showed it does without, and a plan needed that.
RefinementProposal narrowedToSituation(GroundingContext& ctx, std::uint32_t schema,
                                       const ActionModel& model,
                                       const VerificationOutcome& outcome,
                                       RefinementProposal proposal) {
  const SchemaState& s = ctx.schemas[schema];
  const model::ActionSchema& decl = s.schema.decl;
  std::vector<std::vector<bool>> good, bad;
  std::vector<const TrialRecord*> good_records;
  for (const JudgedTrial& j : judgeTrials(ctx, schema, model, outcome.trials)) {
    if (!j.verdict.applicable) continue;
    (j.verdict.consistent ? good : bad)
        .push_back(lift(ctx.domain, decl, s.space, *j.record, ctx.relevance()).start);
    if (j.verdict.consistent) good_records.push_back(j.record);
  }
  if (good.size() < 2 || bad.empty()) return proposal;
  // Of a kind the task sets' inits state first (they start there: a book on a table), then
  // the literal that keeps the most.
  std::optional<std::size_t> best;
  std::pair<bool, std::size_t> best_score{false, 0};
  std::size_t best_kept = 0;
  for (std::size_t l = 0; l < s.space.literals.size(); ++l) {
    if (contains(model.pre, s.space.literals[l]) || contains(s.relaxed_away, s.space.literals[l]) ||
        requiresOwnEffect(model, s.space.literals[l]) ||
        breaksWhileRunning(ctx, model, s.space.literals[l], good_records))
      continue;
    if (std::any_of(bad.begin(), bad.end(), [&](const std::vector<bool>& st) { return st[l]; }))
      continue;
    auto kept = static_cast<std::size_t>(
        std::count_if(good.begin(), good.end(), [&](const std::vector<bool>& st) { return st[l]; }));
    std::pair<bool, std::size_t> score{declaredKind(ctx, decl, s.space.literals[l]), kept};
    if (kept >= 2 && score > best_score) {
      best = l;
      best_score = score;
      best_kept = kept;
    }
  }
  if (!best) return proposal;
  RefinementProposal out;
  out.model = model;
  out.model->pre.push_back(s.space.literals[*best]);
  canonicalize(*out.model);
  const std::string text = literalText(ctx.domain, decl, s.space.literals[*best]);
  out.changes.push_back({s.schema.name(ctx.domain), "added precondition", text,
                         "no literal held in every consistent trial; " + text + " held in " +
                             std::to_string(best_kept) + "/" + std::to_string(good.size()) +
                             " consistent trials and in none of " + std::to_string(bad.size()) +
                             " inconsistent ones",
                         ctx.cycle});
  return out;
}

// A schema derived from a policy template has the template's parameters only, and what it
// needs can be over an object it does not bind. Two signs of that: the refiner gives it a
// stale delete over such an object (TopGrasp(r, x) deleting On(x, _)), or finds no literal
// over the parameters that separates success from failure while one over an object they relate
// to does (PourInto(r, src, dst) works where On(dst, s) and InReach(r, s), extension.h). The
// schema is then extended by that object and induced again.
RefinementProposal extendedInstead(GroundingContext& ctx, std::uint32_t schema,
                                   const ActionModel& model, const VerificationOutcome& outcome,
                                   RefinementProposal proposal) {
  const Schema& derived = ctx.schemas[schema].schema;
  if (!derived.extendable() || !derived.decl.del.hole) return proposal;
  const std::string name = derived.name(ctx.domain);
  std::optional<Pattern> unbound;
  std::vector<Literal> conditions;  // what the new parameter must satisfy in pre
  std::string evidence;
  if (proposal.model) {
    // Not a delete that widens one of the model's (a second holder freed): that stays a
    // stale delete, as in induction.
    for (const Pattern& p : proposal.model->del)
      if (wildcardCount(p) == 1 && !contains(model.del, p) && !widensDelete(model.del, p))
        unbound = p;
    if (!unbound) return proposal;
    const std::string pattern = literalText(ctx.domain, derived.decl, *unbound);
    evidence = "the policy changes " + pattern + ", an object the action does not bind";
    for (const Refinement& c : proposal.changes)
      if (c.change == pattern) evidence = c.evidence;
  } else {
    // All the schema's trials, not only this verification's: a copy (PutInside_bin) starts
    // with the original's trials that fit it, and the consistent ones among them count.
    std::optional<ParameterExtension> ext =
        separatingExtension(ctx, schema, judgeTrials(ctx, schema, model, ctx.schemas[schema].trials));
    if (!ext) return proposal;
    unbound = ext->pattern;
    Literal own = ext->pattern;
    for (Term& t : own.args)
      if (t.kind == Term::Kind::Wildcard) {
        t.kind = Term::Kind::Param;
        t.param = static_cast<std::uint32_t>(derived.decl.params.size());
      }
    conditions = {own, ext->condition};
    evidence = std::to_string(ext->consistent) + " consistent trials started where " +
               literalText(ctx.domain, derived.decl, ext->pattern) + " named an object o with " +
               "the condition over o; " + std::to_string(ext->separated) + " of " +
               std::to_string(ext->inconsistent) + " inconsistent ones did not";
  }
  ctx.extend(schema, *unbound, false);
  const model::ActionSchema& decl = ctx.schemas[schema].schema.decl;
  std::string why;
  // A new delete changes what the trials say about the effects: induce again. A condition
  // over the new parameter leaves the effects as they were verified against.
  std::optional<ActionModel> m = conditions.empty()
                                     ? inducedModel(ctx, schema, ctx.schemas[schema].required_add, &why)
                                     : std::optional<ActionModel>(model);
  if (!m) return proposal;
  for (const Literal& l : conditions)
    if (!contains(m->pre, l)) m->pre.push_back(l);
  canonicalize(*m);
  const model::Parameter& added = decl.params.back();
  std::string change = ctx.domain.nameOf(added.name) + ": " +
                       ctx.domain.nameOf(ctx.domain.types[added.type.object_type].name);
  for (const Literal& l : conditions) change += ", pre " + literalText(ctx.domain, decl, l);
  RefinementProposal out;
  out.model = std::move(*m);
  out.changes.push_back({name, "added parameter", change,
                         evidence + (conditions.empty() ? "; the model is induced again over it" : ""),
                         ctx.cycle});
  return out;
}

}  // namespace btgc::ground
