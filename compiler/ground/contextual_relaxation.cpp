// The contextual proposer's relaxation: an action tried without one precondition of its model,
// which is dropped when the trials say the action does not need it. The class is declared in
// contextual_proposer_impl.h; contextual_proposer.cpp proposes models and reads the planning
// contexts that ask for a relaxation.
//
// A relaxation is asked for a precondition that blocks an achiever or is never reachable
// (relax), one that nothing can make true (relaxDeadPreconditions), or, when the contexts name
// no culprit, the one whose removal lets the planner plan the most tasks more (relaxWhatIf).
// relaxLifted runs trials from starts where the precondition is false and the rest of pre holds,
// spread over the types of its parameters, and judges them against the model without it
// (probeRelaxation; a consistent trial where no effect happened says nothing and is left out):
// - consistent at the rate verification asks, in kMinRelaxEvidence trials or more: the
//   precondition is dropped;
// - else the trials without it are read for another mode of the policy (reinduceWithout), a new
//   candidate or, beside a verified model, a variant of the schema (proposeVariant);
// - else, consistent for a narrower type of one parameter only: a copy of the action narrowed to
//   that type goes without it (splitType, addTypedCopy), after more trials of a type that came
//   close.
// A relaxed model also deletes what its trials made false that only the dropped precondition
// ruled out (addStaleDeletes). A relaxation tried already, or rejected, is not tried again
// (relaxationTried). See docs/grounding.md, Phase 1: "Relaxing for one type only" and "What a
// relaxation makes false".
#include <algorithm>
#include <set>

#include "compiler/ground/completeness.h"
#include "compiler/ground/contextual_proposer_impl.h"
#include "compiler/ground/evidence_model.h"
#include "compiler/ground/induce.h"

namespace btgc::ground::detail {

// Trials without a precondition that must have run before it is dropped: in the simulation most
// starts of a strange situation do not set up, and one lucky trial is no evidence.
constexpr std::size_t kMinRelaxEvidence = 2;

// Tries the action without one precondition (identified by a ground literal of an instance).
std::size_t ContextualProposer::relax(GroundingContext& ctx, const PlanCheck& check,
                                      const plan::ActionInstance& a, const GroundLiteral& blocking,
                                      std::uint32_t task_set, std::size_t& budget) {
  if (a.action >= check.action_schema.size()) return 0;
  std::uint32_t schema = check.action_schema[a.action];
  const ActionModel* current = currentModel(ctx, schema);
  if (!current) return 0;
  const model::TaskSet& set = ctx.taskSet(task_set);
  for (const Literal& l : current->pre) {
    std::optional<Atom> g = groundLiteral(l, a.args, ctx.domain, set);
    if (g && *g == toAtom(blocking) && l.negated == blocking.negated)
      return relaxLifted(ctx, schema, l, budget);
  }
  return 0;
}

// Whether the model without `pre` was tried already, or rejected in verification.
bool ContextualProposer::relaxationTried(const GroundingContext& ctx, std::uint32_t schema,
                                         const ActionModel& model, const Literal& pre) const {
  const SchemaState& s = ctx.schemas[schema];
  ActionModel relaxed = model;
  erase(relaxed.pre, pre);
  const std::string text = ctx.text(schema, relaxed);
  // A precondition refinement added to a written model was added because verification rejected
  // the model without it; its starts seldom tell the types it matters for apart (Place's Clear(s)
  // for cups, not for tables), so that rejection does not count as the experiment.
  const bool refined_into_written = !s.schema.decl.pre.hole && !contains(s.schema.given().pre, pre);
  return (!refined_into_written &&
          std::find(s.rejected.begin(), s.rejected.end(), text) != s.rejected.end()) ||
         std::find(s.relaxations.begin(), s.relaxations.end(), text) != s.relaxations.end();
}

// Trials from starts where `pre` is false and the rest of the precondition holds. Consistent
// enough: the precondition goes. Consistent only for some type of one parameter (placing on a
// table that is not clear works, on a cup that is not does not): a copy of the action narrowed
// to that type goes without it.
// `pre` is taken by value and `s` is not used after addSchema(): adding a schema reallocates
// ctx.schemas, and callers pass literals of the schema's own model.
std::size_t ContextualProposer::relaxLifted(GroundingContext& ctx, std::uint32_t schema,
                                            const Literal pre, std::size_t& budget) {
  if (budget < kTargetedTrials) return 0;
  SchemaState& s = ctx.schemas[schema];
  const ActionModel* current = currentModel(ctx, schema);
  if (!current) return 0;
  if (relaxationTried(ctx, schema, *current, pre)) return 0;
  const ActionModel unrelaxed = *current;
  ActionModel relaxed = *current;
  erase(relaxed.pre, pre);
  std::string text = literalText(ctx.domain, s.schema.decl, pre);
  std::string relaxed_text = ctx.text(schema, relaxed);
  s.relaxations.push_back(relaxed_text);
  std::vector<Literal> holds = relaxed.pre;
  Literal opposite = pre;
  opposite.negated = !opposite.negated;
  holds.push_back(opposite);
  StartQuery q = startsWhere(schema, 2 * kTargetedTrials, holds);
  for (const model::Term& t : pre.args)
    if (t.kind == model::Term::Kind::Param) q.balance_types.push_back(t.param);
  std::vector<std::size_t> ids;
  std::vector<JudgedTrial> judged;
  std::size_t unchanged = 0;
  spend(budget, probeRelaxation(ctx, q, relaxed, "relax " + text, ids, judged, unchanged));
  std::size_t consistent = 0;
  for (const JudgedTrial& j : judged) consistent += j.verdict.consistent;
  const std::string name = s.schema.name(ctx.domain);
  if (judged.size() >= kMinRelaxEvidence &&
      double(consistent) >= ctx.options.min_success_rate * double(judged.size())) {
    ctx.refinements.push_back({name, "dropped precondition", text,
                               name + " ended consistent in " + std::to_string(consistent) + "/" +
                                   std::to_string(judged.size()) + " trials started where " + text +
                                   " did not hold" +
                                   (unchanged ? " (" + std::to_string(unchanged) +
                                                    " more changed nothing)"
                                              : ""),
                               ctx.cycle});
    addStaleDeletes(ctx, schema, name, unrelaxed, relaxed, judged, pre);
    ctx.schemas[schema].relaxed_away.push_back(pre);
    return ctx.propose(schema, relaxed, "relaxed " + text) ? 1 : 0;
  }
  s.note = text + " is needed: consistent in " + std::to_string(consistent) + "/" +
           std::to_string(judged.size()) + " trials without it";
  if (std::size_t n = reinduceWithout(ctx, schema, pre, ids)) return n;
  // A variant may have been added: `s` may dangle.
  if (ctx.schemas[schema].schema.specialized) return 0;  // a copy of a copy: the situations multiply
  std::optional<TypeSplit> split = splitType(ctx, schema, judged, ctx.options.min_success_rate);
  // Too few trials of a type that looks like the situation to tell, one of its failures a
  // policy that failed after its effects held (tables 2/3, box tops 0/3, the table's failure
  // a retreat that had to flip the arm once the box stood there): more trials of that type
  // decide. A failure short of the effects is evidence, and decides as it is.
  std::optional<TypeSplit> near = split ? std::nullopt : splitType(ctx, schema, judged, 0.5);
  auto failedAfterEffects = [&](const TypeSplit& t) {
    for (const JudgedTrial& j : judged)
      if (!j.verdict.consistent && !j.record->result.policy_succeeded && j.verdict.unmet.empty() &&
          j.verdict.interrupted.empty() && j.verdict.effected &&
          ctx.domain.isSubtype(
              ctx.taskSet(j.record->task_set).objects.at(j.record->binding[t.param]).type, t.type))
        return true;
    return false;
  };
  if (near && near->trials < 2 * kTargetedTrials && budget >= kTargetedTrials &&
      failedAfterEffects(*near)) {
    StartQuery more = q;
    more.balance_types.clear();
    more.param_types.push_back({near->param, near->type});
    const std::string type = ctx.domain.nameOf(ctx.domain.types[near->type].name);
    spend(budget, probeRelaxation(ctx, more, relaxed, "relax " + text + " (" + type + ")", ids,
                                  judged, unchanged));
    split = splitType(ctx, schema, judged, ctx.options.min_success_rate);
    consistent = 0;
    for (const JudgedTrial& j : judged) consistent += j.verdict.consistent;
  }
  if (split) {
    const SchemaState& here = ctx.schemas[schema];
    const std::string type = ctx.domain.nameOf(ctx.domain.types[split->type].name);
    const std::string param = ctx.domain.nameOf(here.schema.decl.params[split->param].name);
    std::vector<Literal> relaxed_away = here.relaxed_away;
    relaxed_away.push_back(pre);
    std::vector<JudgedTrial> of_type;
    for (const JudgedTrial& j : judged)
      if (ctx.domain.isSubtype(
              ctx.taskSet(j.record->task_set).objects.at(j.record->binding[split->param]).type,
              split->type))
        of_type.push_back(j);
    std::optional<std::uint32_t> copy = addTypedCopy(ctx, schema, split->param, split->type);
    if (!copy) {
      // Split off for another precondition already (NavigateTo_fixture, without Clear(s2)):
      // that copy is the one to try without this one too.
      std::optional<std::uint32_t> existing =
          findSchema(ctx, copyName(ctx, schema, split->param, split->type));
      const ActionModel* theirs = existing ? currentModel(ctx, *existing) : nullptr;
      if (!theirs || !contains(theirs->pre, pre)) return 0;
      return relaxLifted(ctx, *existing, pre, budget);
    }
    const std::uint32_t added = *copy;  // `s` dangles from here on
    ctx.schemas[added].relaxed_away = std::move(relaxed_away);
    const std::string copy_name = ctx.schemas[added].schema.name(ctx.domain);
    ctx.refinements.push_back(
        {name, "specialized", copy_name + " (" + param + ": " + type + ") without " + text,
         name + " without " + text + " ended consistent in " + std::to_string(split->consistent) +
             "/" + std::to_string(split->trials) + " trials where " + param + " was a " + type +
             " and in " + std::to_string(consistent) + "/" + std::to_string(judged.size()) +
             " trials overall",
         ctx.cycle});
    addStaleDeletes(ctx, schema, copy_name, unrelaxed, relaxed, of_type, pre);
    return ctx.propose(added, relaxed, "specialized from " + name) ? 1 : 0;
  }
  return 0;
}

// Runs the query's trials of a relaxation and judges them against the relaxed model,
// appending their ids and the judged ones that count. A consistent trial where no effect
// happened says nothing either way (MoveTo to where the base already reaches, Place with an
// empty hand of an object already there): it is left out, or a place would learn to do
// without the object in its hand. Returns the trials run.
std::size_t ContextualProposer::probeRelaxation(GroundingContext& ctx, const StartQuery& q,
                                                const ActionModel& relaxed,
                                                const std::string& purpose,
                                                std::vector<std::size_t>& ids,
                                                std::vector<JudgedTrial>& judged,
                                                std::size_t& unchanged) {
  const std::size_t before = ctx.schemas[q.schema].trials.size();
  const std::size_t ran = probe(ctx, q, purpose);
  const std::vector<std::size_t>& trials = ctx.schemas[q.schema].trials;
  const std::vector<std::size_t> fresh(trials.begin() + static_cast<std::ptrdiff_t>(before), trials.end());
  ids.insert(ids.end(), fresh.begin(), fresh.end());
  const bool has_effects = !relaxed.add.empty() || !relaxed.del.empty();
  for (JudgedTrial& j : judgeTrials(ctx, q.schema, relaxed, fresh)) {
    if (!j.verdict.applicable) continue;
    if (j.verdict.consistent && has_effects && !j.verdict.effected) {
      ++unchanged;
      continue;
    }
    judged.push_back(j);
  }
  return ran;
}

// What the relaxation's consistent trials made false that the relaxed model keeps believing
// it deletes: a grasp from a full hand drops what the hand held (Holding(r, _)). Only a
// belief the dropped precondition ruled out: one that no start where it held (judged by
// `unrelaxed`, among the schema's trials so far) could have had, over an object of the
// precondition. Others (a drive's reach of where it stood, for a drive relaxed of Clear(s2))
// are the verifier's and the refiner's, who see all the schema's evidence.
// `schema` ran the trials; `name` is the action that gets the deletes (it or its typed copy).
void ContextualProposer::addStaleDeletes(GroundingContext& ctx, std::uint32_t schema,
                                         const std::string& name, const ActionModel& unrelaxed,
                                         ActionModel& relaxed,
                                         const std::vector<JudgedTrial>& judged,
                                         const Literal& dropped_literal) {
  const std::string dropped = literalText(ctx.domain, ctx.schemas[schema].schema.decl, dropped_literal);
  const std::vector<JudgedTrial> before = judgeTrials(ctx, schema, unrelaxed, ctx.schemas[schema].trials);
  auto protectedBy = [&](const Literal& pattern) {
    for (const JudgedTrial& j : before) {
      if (!j.verdict.applicable) continue;
      const model::TaskSet& set = ctx.taskSet(j.record->task_set);
      std::vector<Atom> declared = groundClause(ctx.domain, set, relaxed.del, j.record->binding,
                                                j.record->result.start);
      for (const Atom& a : j.record->result.start.atoms())
        if (matches(pattern, a, j.record->binding, ctx.domain, set) &&
            std::find(declared.begin(), declared.end(), a) == declared.end())
          return false;
    }
    return true;
  };
  auto sharesObject = [&](const Literal& pattern) {
    for (const model::Term& t : pattern.args)
      for (const model::Term& d : dropped_literal.args)
        if (t.kind == model::Term::Kind::Param && d.kind == model::Term::Kind::Param && t.param == d.param)
          return true;
    return false;
  };
  // A state that turned into another of the same objects (a cup no longer empty because it
  // is half full) is an effect the model lacks, not a belief lost: a delete alone would hide
  // it from the planning contexts that ask for the add.
  auto turnedIntoAnother = [&](const Literal& pattern) {
    for (const JudgedTrial& j : judged) {
      if (!j.verdict.consistent) continue;
      const model::TaskSet& set = ctx.taskSet(j.record->task_set);
      for (const Atom& gone : j.verdict.undeclared_deletes) {
        if (!matches(pattern, gone, j.record->binding, ctx.domain, set)) continue;
        for (const Atom& a : j.verdict.undeclared_adds)
          if (a.args == gone.args && a.predicate != gone.predicate) return true;
      }
    }
    return false;
  };
  for (const StaleBelief& b : staleBeliefs(ctx, schema, relaxed, judged)) {
    if (!sharesObject(b.pattern) || !protectedBy(b.pattern) || turnedIntoAnother(b.pattern))
      continue;
    relaxed.del.push_back(b.pattern);
    ctx.refinements.push_back(
        {name, "added stale delete", literalText(ctx.domain, ctx.schemas[schema].schema.decl, b.pattern),
         name + " made " + b.example + " false in " + std::to_string(b.deleted) + "/" +
             std::to_string(b.opportunities) + " consistent trials started without " + dropped +
             ", where it held at the start",
         ctx.cycle});
  }
}

// A precondition no plan can reach, and the policy did something else from starts without it
// (pour_into from a full source, where the model learned pouring from a half-full one): the
// model those trials support is another candidate. Only for holes; the written clauses stay.
// When the schema's model is verified, both are true of the policy in different situations
// (pouring into an empty cup half-fills it, into a half-full one fills it): the new model goes
// to a variant, a copy of the schema named after the precondition that sets its situation
// apart (proposeVariant), and the verified one stays.
std::size_t ContextualProposer::reinduceWithout(GroundingContext& ctx, std::uint32_t schema,
                                                const Literal& pre,
                                                const std::vector<std::size_t>& ids) {
  SchemaState& s = ctx.schemas[schema];
  if (!s.schema.decl.pre.hole || !s.schema.decl.add.hole) return 0;
  std::vector<LiftedTrial> without;
  for (LiftedTrial& t : ctx.lifted(schema))
    if (std::find(ids.begin(), ids.end(), t.record->id) != ids.end()) without.push_back(std::move(t));
  InductionOptions opt;
  opt.relevant = ctx.relevance();
  Induction ind = induce(ctx.domain, s.schema, s.space, without, opt);
  if (!ind.model || contains(ind.model->pre, pre)) return 0;
  // Only another effect makes it another candidate: the same adds under other preconditions
  // (a grasp from where the blocked instance wanted it) would just replace a better model.
  const ActionModel* current = currentModel(ctx, schema);
  if (current && std::all_of(ind.model->add.begin(), ind.model->add.end(),
                             [&](const Literal& a) { return contains(current->add, a); }))
    return 0;
  ActionModel m = withoutImpliedPreconditions(ctx, schema, *ind.model);
  canonicalize(m);
  const std::string text = literalText(ctx.domain, s.schema.decl, pre);
  const std::string why =
      "induced from " + std::to_string(ind.focus.size()) + " trials started without " + text;
  ctx.trace("reinduce " + s.schema.name(ctx.domain) + " without " + text + ": " + ctx.text(schema, m));
  if (!s.verified) {
    // A candidate that planning asked for, still to be verified, gives way only if the tasks
    // lose nothing: the pour from a full jug that a half-full cup needs is not replaced by
    // the pour from a half-full one, which no task can start, nor the put into an open oven
    // by the put onto a closed one when that plans no more. (One read off the first trials
    // gives way, and its other modes are found in turn.)
    if (s.candidate && !s.required_add.empty()) {
      const bool adds_required = std::all_of(s.required_add.begin(), s.required_add.end(),
                                             [&](const Literal& l) { return contains(m.add, l); });
      const std::size_t with_candidate = planAll(ctx, ModelSet::WithCandidates).solved;
      std::optional<ActionModel> kept = ctx.schemas[schema].candidate;
      ctx.schemas[schema].candidate = m;
      const std::size_t with_new = planAll(ctx, ModelSet::WithCandidates).solved;
      ctx.schemas[schema].candidate = std::move(kept);
      if (with_new < with_candidate || (with_new == with_candidate && !adds_required)) {
        ctx.trace("reinduce " + ctx.schemas[schema].schema.name(ctx.domain) +
                  ": kept the candidate, " + std::to_string(with_candidate) + " tasks plan with it and " +
                  std::to_string(with_new) + " with the model induced without " + text);
        // Both may be true of the policy in different situations (filling a half-full cup
        // after half-filling an empty one): the new model goes to a variant.
        if (s.schema.specialized) return 0;
        const ActionModel kept_model = *ctx.schemas[schema].candidate;
        return proposeVariant(ctx, schema, m, why, kept_model, "candidate");
      }
    }
    return ctx.propose(schema, m, why) ? 1 : 0;
  }
  if (s.schema.specialized) return 0;  // a variant of a variant: the situations multiply
  const ActionModel verified_model = s.verified->model;
  return proposeVariant(ctx, schema, m, why, verified_model, "verified model");
}

// A copy of the schema for a model of another situation, named after the first precondition
// literal that the schema's verified model does not have (PourInto_IsHalfFull).
// `verified` is the model the schema keeps (`kept_as` says which: its verified model, or the
// candidate still to be verified); taken by value, as adding the variant moves ctx.schemas.
std::size_t ContextualProposer::proposeVariant(GroundingContext& ctx, std::uint32_t schema,
                                               const ActionModel& m, const std::string& why,
                                               const ActionModel verified,
                                               const std::string& kept_as) {
  const SchemaState& s = ctx.schemas[schema];
  const std::string name = s.schema.name(ctx.domain);
  // The literal named: one the kept model makes true or false (the other way round of a
  // toggle is where the switch is off, not where the device is clear), then a positive one.
  auto rank = [&](const Literal& l) {
    Literal positive = l;
    positive.negated = false;
    const bool changed = contains(verified.add, positive) || contains(verified.del, positive);
    return (changed ? 2 : 0) + (l.negated ? 0 : 1);
  };
  std::optional<Literal> distinct;
  for (const Literal& l : m.pre)
    if (!contains(verified.pre, l) && (!distinct || rank(l) > rank(*distinct))) distinct = l;
  if (!distinct) return 0;
  // Named after the literal's predicate, and its parameters too when another variant has that
  // name (PourInto_IsHalfFull from a half-full source, PourInto_IsHalfFull_dst into a half-full
  // cup).
  auto taken = [&](const std::string& candidate) {
    return std::any_of(ctx.schemas.begin(), ctx.schemas.end(), [&](const SchemaState& other) {
      return other.schema.name(ctx.domain) == candidate;
    });
  };
  std::string variant_name = name + "_" + (distinct->negated ? "not" : "") +
                             ctx.domain.nameOf(ctx.domain.predicates[distinct->predicate].name);
  if (taken(variant_name))
    for (const model::Term& t : distinct->args)
      if (t.kind == model::Term::Kind::Param)
        variant_name += "_" + ctx.domain.nameOf(s.schema.decl.params[t.param].name);
  if (taken(variant_name)) return 0;
  Schema variant = s.schema;
  variant.decl.name = ctx.domain.symbols.intern(variant_name);
  variant.source = model::kNone;
  variant.specialized = true;
  variant.variant = true;
  const std::string verified_text = ctx.text(schema, verified);
  const std::string text = literalText(ctx.domain, s.schema.decl, *distinct);
  std::uint32_t added = ctx.addSchema(std::move(variant));  // `s` dangles from here on
  ctx.sampler.inherit(schema, added);
  ctx.refinements.push_back({name, "added variant", variant_name + " (pre " + text + ")",
                             why + "; " + name + " keeps its " + kept_as + " (" + verified_text + ")",
                             ctx.cycle});
  return ctx.propose(added, m, why) ? 1 : 0;
}

std::optional<std::uint32_t> ContextualProposer::findSchema(const GroundingContext& ctx,
                                                            const std::string& name) const {
  for (std::uint32_t i = 0; i < ctx.schemas.size(); ++i)
    if (ctx.schemas[i].schema.name(ctx.domain) == name) return i;
  return std::nullopt;
}

// A copy of the schema whose parameter takes only a narrower type (Place_place, PutInside_bin),
// with the hyperparameter search where the original's is. Returns its index; references into
// ctx.schemas stay valid, but the caller's view of the original must not be used for the copy.
// nullopt when a schema of that name exists already (split once for one literal, a schema can
// be split for another by the same type: two PlaceOn_block would make the grounded .btg fail).
std::optional<std::uint32_t> ContextualProposer::addTypedCopy(GroundingContext& ctx,
                                                              std::uint32_t schema,
                                                              std::uint32_t param,
                                                              model::TypeId type) {
  const std::string name = copyName(ctx, schema, param, type);
  for (const SchemaState& other : ctx.schemas)
    if (other.schema.name(ctx.domain) == name) return std::nullopt;
  Schema narrowed = ctx.schemas[schema].schema;
  narrowed.decl.params[param].type.object_type = type;
  narrowed.decl.name = ctx.domain.symbols.intern(name);
  narrowed.source = model::kNone;
  narrowed.specialized = true;
  std::uint32_t added = ctx.addSchema(std::move(narrowed));
  ctx.sampler.inherit(schema, added);
  return added;
}

// The name of a copy narrowed to `type`: the schema's and the type's. A copy of a copy is
// named after the original when the narrowed parameter is the one its name says
// (PutInside_fixture narrowed to containers is PutInside_container).
std::string ContextualProposer::copyName(const GroundingContext& ctx, std::uint32_t schema,
                                         std::uint32_t param, model::TypeId type) const {
  const Schema& from = ctx.schemas[schema].schema;
  std::string base = from.name(ctx.domain);
  const std::string suffix =
      "_" + ctx.domain.nameOf(ctx.domain.types[from.decl.params[param].type.object_type].name);
  if (from.specialized && base.size() > suffix.size() &&
      base.compare(base.size() - suffix.size(), suffix.size(), suffix) == 0)
    base.resize(base.size() - suffix.size());
  return base + "_" + ctx.domain.nameOf(ctx.domain.types[type].name);
}

// The TypeSplit (contextual_proposer_impl.h) the judged trials support at `rate`, if any.
std::optional<ContextualProposer::TypeSplit> ContextualProposer::splitType(
    const GroundingContext& ctx, std::uint32_t schema, const std::vector<JudgedTrial>& judged,
    double rate) const {
  const model::ActionSchema& decl = ctx.schemas[schema].schema.decl;
  for (std::uint32_t p = 0; p < decl.params.size(); ++p) {
    const model::TypeId declared = decl.params[p].type.object_type;
    std::set<model::TypeId> candidates;
    for (const JudgedTrial& j : judged) {
      if (!j.verdict.consistent) continue;
      const model::TaskSet& set = ctx.taskSet(j.record->task_set);
      for (model::TypeId t = set.objects.at(j.record->binding[p]).type; t != model::kNone;
           t = ctx.domain.types[t].parent)
        if (t != declared && ctx.domain.isSubtype(t, declared)) candidates.insert(t);
    }
    std::optional<TypeSplit> best;
    for (model::TypeId t : candidates) {
      std::size_t ok = 0, of_type = 0;
      for (const JudgedTrial& j : judged) {
        const model::TaskSet& set = ctx.taskSet(j.record->task_set);
        if (!ctx.domain.isSubtype(set.objects.at(j.record->binding[p]).type, t)) continue;
        ++of_type;
        ok += j.verdict.consistent;
      }
      // The rate a model must reach to be verified, not every trial: in the physics one arrival
      // timeout among the table's trials is noise, not evidence against the type. And a
      // contrast: fewer than half of the other types' trials consistent (a grasp without an
      // empty hand, 3/4 from blocks and 2/4 from the table, is no type's situation).
      const std::size_t others = judged.size() - of_type;
      std::size_t others_ok = 0;
      for (const JudgedTrial& j : judged)
        others_ok += j.verdict.consistent ? 1 : 0;
      others_ok -= ok;
      if (ok >= 2 && double(ok) >= rate * double(of_type) &&
          2 * others_ok < others && (!best || ok > best->consistent))
        best = TypeSplit{p, t, ok, of_type};
    }
    if (best) return best;
  }
  return std::nullopt;
}

// Preconditions nothing can make true: false somewhere initially and added by no model. When
// the planning context says nothing more specific, each is a candidate for relaxation.
std::size_t ContextualProposer::relaxDeadPreconditions(GroundingContext& ctx, std::size_t& budget) {
  std::size_t proposed = 0;
  for (std::uint32_t i = 0; i < ctx.schemas.size() && budget >= kTargetedTrials; ++i) {
    const ActionModel* m = currentModel(ctx, i);
    if (!m || ctx.schemas[i].schema.specialized) continue;
    const std::vector<Literal> pre = m->pre;  // relaxLifted may add schemas: `m` can dangle
    for (const Literal& l : pre) {
      if (l.negated) continue;
      bool added = false;
      for (std::uint32_t j = 0; j < ctx.schemas.size() && !added; ++j)
        if (const ActionModel* other = currentModel(ctx, j))
          for (const Literal& a : other->add) added = added || a.predicate == l.predicate;
      if (added) continue;
      proposed += relaxLifted(ctx, i, l, budget);
      if (proposed) return proposed;
    }
  }
  return proposed;
}

// The contexts name no single culprit when the preconditions are each reachable but not in the
// order a plan needs them (a base that only drives with an empty hand cannot carry anything
// anywhere). Ask the planner instead: the precondition whose removal plans the most tasks more
// is tried without, from starts where it is false. Preconditions an action consumes (del) and
// literals the user wrote stay; one refinement added to a written model is a hypothesis too
// (Place's Clear(s), learned from a cup with a carton on it, keeps the carton from going back to
// its table beside the cup).
std::size_t ContextualProposer::relaxWhatIf(GroundingContext& ctx, const PlanCheck& check,
                                            std::size_t& budget, std::size_t attempts) {
  if (budget < 2 * kTargetedTrials || !check.domain) return 0;
  struct Candidate {
    std::uint32_t schema;
    Literal literal;
    std::size_t solved, rank;
  };
  std::vector<Candidate> candidates;
  for (std::size_t k = 0; k < check.action_schema.size(); ++k) {
    const std::uint32_t schema = check.action_schema[k];
    const SchemaState& s = ctx.schemas[schema];
    const ActionModel* current = currentModel(ctx, schema);
    if (!current) continue;
    for (const Literal& l : current->pre) {
      if (!s.schema.decl.pre.hole && contains(s.schema.given().pre, l)) continue;
      if (relaxationTried(ctx, schema, *current, l)) continue;
      // Asked once per round: every failed task of the round asks the same question.
      const std::string question = std::to_string(k) + " " + literalText(ctx.domain, s.schema.decl, l);
      auto known = what_if_solved_.find(question);
      if (known == what_if_solved_.end()) {
        model::Domain what_if = *check.domain;
        erase(what_if.actions[k].pre.literals, l);
        known = what_if_solved_.emplace(question, check.solved + tasksSolved(what_if, &check.failed)).first;
      }
      const std::size_t solved = known->second;
      // Of as many tasks, a literal the action does not consume first: a grasp needs the empty
      // hand it fills, while a door need not find the oven on that opening switches off.
      const std::size_t rank = 2 * solved + (contains(current->del, l) ? 0 : 1);
      if (solved > check.solved) candidates.push_back({schema, l, solved, rank});
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.rank > b.rank; });
  // The best answer may be a literal the action needs (a grasp without reach "plans" every
  // task): its trials say so. A failed task's contexts try the best answer only, so that the
  // others' contexts keep their budget; when the round proposed nothing, the next answers are
  // tried while the budget lasts.
  for (const Candidate& c : candidates) {
    if (budget < kTargetedTrials || attempts == 0) return 0;
    const model::ActionSchema& decl = ctx.schemas[c.schema].schema.decl;
    const ActionModel* current = currentModel(ctx, c.schema);
    if (!current || !contains(current->pre, c.literal) ||
        relaxationTried(ctx, c.schema, *current, c.literal))
      continue;  // changed by an earlier relaxation of this round
    ctx.trace("what-if: without " + literalText(ctx.domain, decl, c.literal) + " in " +
              ctx.schemas[c.schema].schema.name(ctx.domain) + ", " + std::to_string(c.solved) +
              " tasks plan (now " + std::to_string(check.solved) + ")");
    --attempts;
    if (std::size_t n = relaxLifted(ctx, c.schema, c.literal, budget)) return n;
  }
  if (candidates.empty()) ctx.trace("what-if: no precondition's removal plans more tasks");
  return 0;
}

}  // namespace btgc::ground::detail
