// The contextual proposer: the offline, deterministic ModelProposer.
//
// It never enumerates the model space. A schema written out in full is proposed as written. A
// schema with holes gets its holes from execution evidence: its policy is probed from reachable
// and random states, and induce() reads the model off the trials (induce.h). The planning
// contexts of failed tasks then steer further evidence:
// - a literal no action adds (a missing achiever, an unmet frontier literal): a schema whose
//   trials made it true is asked to add it (induction focused on those trials); if none did,
//   targeted trials run each type-compatible schema from starts where the literal is false;
// - a precondition that blocks an achiever or is never reachable: the schema is tried from
//   starts where that literal is false and the rest of pre holds; if it stays consistent, the
//   precondition is dropped, else the trials without it are read for another mode of the policy;
// - no culprit named: the planner is asked which precondition's removal would plan more tasks.
// Refinement of failed verifications is the Refiner's (refiner.h); this proposer adds a
// parameter to a derived schema (extension.h) and narrows a model to the situation most
// successes share when the refiner finds nothing (see docs/grounding.md, Phase 3).
//
// The class is declared in contextual_proposer_impl.h; its relaxation (a precondition dropped
// after trials without it) is in contextual_relaxation.cpp.
#include <algorithm>
#include <limits>
#include <set>

#include "compiler/ground/completeness.h"
#include "compiler/ground/contextual_proposer_impl.h"
#include "compiler/ground/evidence_model.h"
#include "compiler/ground/induce.h"
#include "compiler/ground/proposer.h"
#include "compiler/ground/start_states.h"
#include "compiler/ground/verifier.h"

namespace btgc::ground::detail {

constexpr std::size_t kProbeTrials = 8;      // first evidence for a schema with holes
constexpr std::size_t kContextBudget = 32;   // trials per feedback cycle for context work

std::string ContextualProposer::name() const { return "contextual"; }

std::size_t ContextualProposer::propose(GroundingContext& ctx, const PlanCheck* check) {
  what_if_solved_.clear();  // answers for this round's contexts only
  std::size_t proposed = 0;
  for (std::uint32_t i = 0; i < ctx.schemas.size() && !ctx.stopRequested(); ++i)
    proposed += proposeFromEvidence(ctx, i, check == nullptr);
  if (check) {
    std::size_t budget = kContextBudget;
    for (const FailedTask& f : check->failed) {
      if (ctx.stopRequested()) break;
      proposed += useContext(ctx, *check, f, budget);
    }
    // Nothing in the round, which would end the loop: the what-if answers after the best,
    // with a budget of their own.
    if (proposed == 0 && !ctx.stopRequested()) {
      std::size_t last_resort = kContextBudget;
      proposed += relaxWhatIf(ctx, *check, last_resort, std::numeric_limits<std::size_t>::max());
    }
  }
  return proposed;
}

RefinementProposal ContextualProposer::refine(GroundingContext& ctx, std::uint32_t schema,
                                              const ActionModel& model,
                                              const VerificationOutcome& outcome) {
  RefinementProposal r =
      extendedInstead(ctx, schema, model, outcome, ground::refine(ctx, schema, model, outcome));
  if (!r.model && ctx.schemas[schema].schema.decl.pre.hole)
    r = narrowedToSituation(ctx, schema, model, outcome, r);
  if (!r.model) splitByType(ctx, schema, model);
  return r;
}

// Consistent trials of the narrower type a split at verification needs. Two were chance in
// Storage (symbolic, seed 24): PutInside_bin split off from two puts into the bin kept
// InReach(r, c), which no arm has of a bin, before its trials could show the table it stands on.
constexpr std::size_t kMinTypeSplitEvidence = 4;

// No change to the model explains the failures, but the type of one parameter does: a
// two-arm lift holds a bin in every trial and a lego in none ("too short for two arms"),
// which no literal says, and no trial of another type was consistent. A copy narrowed to that
// type is proposed with the model (splitType); the schema keeps its note, and its trials of
// that type go to the copy too.
void ContextualProposer::splitByType(GroundingContext& ctx, std::uint32_t schema,
                                     const ActionModel& model) {
  if ((model.add.empty() && model.del.empty()) || ctx.schemas[schema].schema.variant) return;
  std::vector<JudgedTrial> judged;
  for (JudgedTrial& j : judgeTrials(ctx, schema, model, ctx.schemas[schema].trials))
    if (j.verdict.applicable) judged.push_back(std::move(j));
  std::optional<TypeSplit> split = splitType(ctx, schema, judged, ctx.options.min_success_rate);
  if (!split || split->consistent < kMinTypeSplitEvidence) return;
  std::size_t consistent = 0;
  for (const JudgedTrial& j : judged) consistent += j.verdict.consistent;
  // Not when other types succeed sometimes: then a literal of a narrower type may be what
  // decides (a press starts an appliance only with its door shut, and c: fixture has no
  // IsClosed(c)), and a copy for one type would leave the others without the effect.
  if (consistent != split->consistent) return;
  const std::string name = ctx.schemas[schema].schema.name(ctx.domain);
  const std::string param =
      ctx.domain.nameOf(ctx.schemas[schema].schema.decl.params[split->param].name);
  const std::string type = ctx.domain.nameOf(ctx.domain.types[split->type].name);
  std::vector<std::size_t> fitting;
  for (std::size_t id : ctx.schemas[schema].trials) {
    const TrialRecord& r = ctx.log[id];
    const model::ObjectIndex o = r.binding.at(split->param);
    if (o != model::kNone &&
        ctx.domain.isSubtype(ctx.taskSet(r.task_set).objects.at(o).type, split->type))
      fitting.push_back(id);
  }
  std::optional<std::uint32_t> copy = addTypedCopy(ctx, schema, split->param, split->type);
  if (!copy) return;
  ctx.schemas[*copy].trials = std::move(fitting);
  ctx.schemas[*copy].schema.extensions = 0;  // its situation may need a parameter of its own
  const std::string copy_name = ctx.schemas[*copy].schema.name(ctx.domain);
  ctx.refinements.push_back(
      {name, "specialized", copy_name + " (" + param + ": " + type + ")",
       name + " ended consistent in " + std::to_string(split->consistent) + "/" +
           std::to_string(split->trials) + " trials where " + param + " was a " + type +
           " and in " + std::to_string(consistent) + "/" + std::to_string(judged.size()) +
           " trials overall, and no literal over its parameters separates them",
       ctx.cycle});
  ctx.propose(*copy, model, "specialized from " + name);
}

// ---- evidence for one schema

// Tried, and no trial's policy ran through.
bool ContextualProposer::neverRanThrough(const GroundingContext& ctx, std::uint32_t schema) const {
  const std::vector<LiftedTrial>& trials = ctx.lifted(schema);
  return !trials.empty() &&
         std::none_of(trials.begin(), trials.end(), [](const LiftedTrial& t) { return t.ran(); });
}

// Tried, and no trial that ran through changed anything (a place probed only with empty hands).
bool ContextualProposer::neverChanged(const GroundingContext& ctx, std::uint32_t schema) const {
  return !ctx.lifted(schema).empty() && effectiveTrials(ctx, schema) == 0;
}

std::size_t ContextualProposer::effectiveTrials(const GroundingContext& ctx,
                                                std::uint32_t schema) const {
  std::size_t n = 0;
  for (const LiftedTrial& t : ctx.lifted(schema))
    if (t.ran() && t.changed()) ++n;
  return n;
}

StartQuery ContextualProposer::startsWhere(std::uint32_t schema, std::size_t count,
                                           std::vector<Literal> holds) {
  StartQuery q;
  q.schema = schema;
  q.count = count;
  q.holds = std::move(holds);
  return q;
}

// Runs q.count trials of the schema's first template from the starts q asks for.
std::size_t ContextualProposer::probe(GroundingContext& ctx, const StartQuery& q,
                                      const std::string& purpose) {
  const std::uint32_t schema = q.schema;
  SchemaState& s = ctx.schemas[schema];
  if (s.schema.decl.policies.empty()) return 0;
  model::PolicyId policy = s.schema.decl.policies.front();
  std::vector<TrialPlan> plans;
  for (const Start& st : chooseStarts(ctx, q, ctx.rng)) {
    TrialPlan p;
    p.schema = schema;
    p.task_set = st.task_set;
    p.binding = st.binding;
    p.policy = policy;
    p.hyperparameters = ctx.sampler.evaluations(schema, policy) == 0 && ctx.options.use_execution_contexts
                            ? ctx.sampler.incumbent(schema, policy)
                            : ctx.sampler.sample(schema, policy, ctx.rng);
    p.start = st.literals;
    p.randomize_others = st.randomize_others;
    p.purpose = purpose;
    plans.push_back(std::move(p));
  }
  std::vector<std::size_t> ids = ctx.run(plans);
  for (std::size_t id : ids) {  // an effect is good news for these hyperparameters
    const TrialRecord& r = ctx.log[id];
    if (!r.result.realized) continue;
    bool changed = r.result.start != r.result.end;
    ctx.sampler.feedback(schema, r.policy, r.hyperparameters,
                         trialScore(false, r.result.policy_succeeded, 0) + (changed ? 0.5 : 0));
  }
  return ids.size();
}

std::size_t ContextualProposer::proposeFromEvidence(GroundingContext& ctx, std::uint32_t schema,
                                                    bool blind) {
  SchemaState& s = ctx.schemas[schema];
  if (s.infeasible || s.candidate || s.verified) return 0;
  if (!s.schema.hasHoles()) return ctx.propose(schema, s.schema.given(), "as written") ? 1 : 0;
  std::string why;
  std::optional<ActionModel> m;
  if (effectiveTrials(ctx, schema) > 0) m = inducedModel(ctx, schema, s.required_add, &why);
  // No model yet, or (without planning contexts) every earlier one was rejected: more
  // evidence from new starts, the pre the user wrote holding when there is one.
  bool stale = m && std::find(s.proposed.begin(), s.proposed.end(), ctx.text(schema, *m)) !=
                        s.proposed.end();
  if (!m || (stale && blind)) {
    std::vector<Literal> holds = s.schema.decl.pre.hole ? std::vector<Literal>{}
                                                        : s.schema.given().pre;
    // A policy that never ran through (a two-arm place from the initial state), or ran and
    // never changed anything (a place probed with empty hands), starts where another action's
    // trials left the objects it is given.
    StartQuery q = startsWhere(schema, kProbeTrials, holds);
    q.created_first = neverRanThrough(ctx, schema) || neverChanged(ctx, schema);
    probe(ctx, q, "probe");
    m = inducedModel(ctx, schema, s.required_add, &why);
  }
  // The trials held another object than the one the policy is given (induce.h,
  // displacedParameter): trials where the policy's own object is in the hand say what the
  // action does over its parameters, before a model without it is proposed.
  if (s.schema.extendable() && s.displaced && !contains(s.displaced_probed, *s.displaced)) {
    const Literal wanted = *s.displaced;
    s.displaced_probed.push_back(wanted);
    std::vector<Literal> holds = s.schema.decl.pre.hole ? std::vector<Literal>{}
                                                        : s.schema.given().pre;
    holds.push_back(wanted);
    probe(ctx, startsWhere(schema, kProbeTrials, holds),
          "probe with " + literalText(ctx.domain, s.schema.decl, wanted));
    m = inducedModel(ctx, schema, s.required_add, &why);
  }
  if (!m) {
    s.note = "no model: " + why;
    return 0;
  }
  return ctx.propose(schema, *m, why) ? 1 : 0;
}

// ---- planning contexts

const ActionModel* ContextualProposer::currentModel(const GroundingContext& ctx,
                                                    std::uint32_t schema) const {
  const SchemaState& s = ctx.schemas[schema];
  if (s.candidate) return &*s.candidate;
  if (s.verified) return &s.verified->model;
  return nullptr;
}

// Binds the literal's parameters to the ground literal's objects; nullopt if types clash.
std::optional<std::vector<ObjectIndex>> ContextualProposer::partialBinding(
    const GroundingContext& ctx, const model::TaskSet& set, const model::ActionSchema& decl,
    const Literal& lifted, const GroundLiteral& ground) const {
  std::vector<ObjectIndex> partial(decl.params.size(), model::kNone);
  for (std::size_t k = 0; k < lifted.args.size(); ++k) {
    const Term& t = lifted.args[k];
    if (t.kind != Term::Kind::Param) return std::nullopt;
    ObjectIndex o = ground.args[k];
    if (!ctx.domain.isSubtype(set.objects[o].type, decl.params[t.param].type.object_type))
      return std::nullopt;
    if (partial[t.param] != model::kNone && partial[t.param] != o) return std::nullopt;
    partial[t.param] = o;
  }
  return partial;
}

// Whether the trials say enough to ask the schema to add the literal. Once achieved for one
// type of a parameter and never for four others (put_inside into the open oven, onto tables),
// it is one trial short of an effect of that type (typedEffect): asked now, the schema would
// be asked to add it everywhere and fail. So the trial that achieved it is replicated first:
// the same objects, and every atom that names one of them as it was at its start (the oven
// open, which a random start seldom has, and which no literal over `c: surface` can say).
// False when the budget has no room for that this cycle.
bool ContextualProposer::enoughOfType(GroundingContext& ctx, const Option& o,
                                      const GroundLiteral& needed, const model::TaskSet& set,
                                      std::size_t& budget) {
  const SchemaState& s = ctx.schemas[o.schema];
  if (!s.schema.decl.add.hole || s.schema.variant || typedEffect(ctx, o.schema, o.lifted) ||
      !typedEffect(ctx, o.schema, o.lifted, 1))
    return true;
  const std::optional<std::size_t> index = indexOf(s.space, o.lifted);
  if (!index || s.schema.decl.policies.empty()) return true;
  if (budget < kTargetedTrials / 2 || ctx.stopRequested()) return false;
  for (const LiftedTrial& t : ctx.lifted(o.schema)) {
    if (!t.ran() || t.start[*index] || !t.end[*index]) continue;
    const TrialRecord& achieved = *t.record;
    auto names = [&](const Atom& a) {
      return std::any_of(a.args.begin(), a.args.end(), [&](ObjectIndex x) {
        return std::find(achieved.binding.begin(), achieved.binding.end(), x) != achieved.binding.end();
      });
    };
    TrialPlan p;
    p.schema = o.schema;
    p.task_set = achieved.task_set;
    p.binding = achieved.binding;
    p.policy = achieved.policy;
    p.hyperparameters = achieved.hyperparameters;
    for (const Atom& a : achieved.result.start.atoms())
      if (names(a)) p.start.push_back(GroundLiteral{a.predicate, a.args, false, {}});
    // The others are random: the effect itself must stay false at the start.
    const model::TaskSet& achieved_set = ctx.taskSet(achieved.task_set);
    if (std::optional<Atom> effect = groundLiteral(o.lifted, t.binding, ctx.domain, achieved_set))
      p.start.push_back(GroundLiteral{effect->predicate, effect->args, true, {}});
    p.purpose = "replicate trial " + std::to_string(achieved.id) + " for " +
                ctx.domain.toString(needed, set);
    spend(budget, ctx.run(std::vector<TrialPlan>(kTargetedTrials / 2, p)).size());
    break;
  }
  return true;
}

std::size_t ContextualProposer::seekAchiever(GroundingContext& ctx, std::uint32_t task_set,
                                             const GroundLiteral& needed, std::size_t& budget,
                                             bool unmodelled_only) {
  const model::TaskSet& set = ctx.taskSet(task_set);
  std::vector<Option> options;
  for (std::uint32_t i = 0; i < ctx.schemas.size(); ++i) {
    const SchemaState& s = ctx.schemas[i];
    if (s.infeasible) continue;
    for (const Literal& l : s.space.literals) {
      if (l.predicate != needed.predicate) continue;
      if (auto partial = partialBinding(ctx, set, s.schema.decl, l, needed))
        options.push_back({i, l, *partial});
    }
  }
  auto adds = [&](const Option& o) {
    const ActionModel* m = currentModel(ctx, o.schema);
    return m && contains(m->add, o.lifted);
  };
  std::set<std::uint32_t> adding;
  for (const Option& o : options)
    if (adds(o)) adding.insert(o.schema);
  if (unmodelled_only && adding.empty()) return 0;
  // A variant of the schema (a copy with the same parameters) may add it there already.
  auto addedAsElsewhere = [&](const Option& o) {
    const std::string text = literalText(ctx.domain, ctx.schemas[o.schema].schema.decl, o.lifted);
    return std::any_of(options.begin(), options.end(), [&](const Option& other) {
      return adds(other) &&
             literalText(ctx.domain, ctx.schemas[other.schema].schema.decl, other.lifted) == text;
    });
  };
  // A schema whose trials already made the literal true. When a model adds it already, the
  // literal is not missing an achiever, the achiever is blocked (relaxation and the what-if
  // questions are for that) — unless that schema's trials made it true through another of its
  // parameters, an effect its model lacks: a pour half fills the cup it pours into as well as
  // the carton it pours from, and a model learned from pours into full cups knows the carton only.
  for (const Option& o : options) {
    if (!adding.empty() && (!adding.count(o.schema) || addedAsElsewhere(o))) continue;
    SchemaState& s = ctx.schemas[o.schema];
    if (contains(s.required_add, o.lifted)) continue;
    // Refused of the schema as a whole, the literal may still be the effect of one type of a
    // parameter, once verification's trials gave the other types their chance (In(x, c) of
    // PutInside_fixture, which the tables among its fixtures never have): the copy of that type
    // is another hypothesis.
    if (contains(s.refused_add, o.lifted)) {
      if (std::optional<std::size_t> n = requireAddOfType(ctx, o.schema, o.lifted, needed, set))
        if (*n) return *n;
      continue;
    }
    std::optional<std::size_t> index = indexOf(s.space, o.lifted);
    bool seen = false;
    for (const LiftedTrial& t : ctx.lifted(o.schema))
      seen = seen || (index && t.ran() && !t.start[*index] && t.end[*index]);
    if (!seen) continue;
    if (!enoughOfType(ctx, o, needed, set, budget)) return 0;  // more next cycle
    if (std::size_t n = requireAdd(ctx, o.schema, o.lifted, needed, set)) return n;
  }
  if (!adding.empty()) return 0;
  // Then a verified action that consumes it, which may be a toggle (press_switch switches off
  // what is on): started where it is false, its policy may make it true, in another situation.
  for (const Option& o : options) {
    if (budget < kTargetedTrials || ctx.stopRequested()) break;
    const SchemaState& s = ctx.schemas[o.schema];
    if (s.verified && s.schema.decl.pre.hole && contains(s.verified->model.pre, o.lifted) &&
        contains(s.verified->model.del, o.lifted))
      if (std::size_t n = toggledBack(ctx, o.schema, o.lifted, o.partial, needed, set, budget))
        return n;
  }
  // Then experiments: the first few candidate schemas from starts where the literal is false,
  // those tried for it in vain the fewest times first (the pie after the chicken leg would
  // repeat the same experiments on the same schemas; the schemas after them get their turn).
  auto inVain = [&](const Option& o) {
    const std::vector<Literal>& v = ctx.schemas[o.schema].sought_in_vain;
    return std::count_if(v.begin(), v.end(), [&](const Literal& l) { return sameLiteral(l, o.lifted); });
  };
  std::stable_sort(options.begin(), options.end(),
                   [&](const Option& a, const Option& b) { return inVain(a) < inVain(b); });
  std::size_t proposed = 0, tried = 0;
  for (const Option& o : options) {
    if (budget < kTargetedTrials || ctx.stopRequested() || tried >= 2) break;
    SchemaState& s = ctx.schemas[o.schema];
    if (contains(s.required_add, o.lifted) || contains(s.refused_add, o.lifted)) continue;
    // An action whose precondition requires the literal is not what adds it; one whose model
    // adds it already is not what is missing (the failure is elsewhere).
    if (!s.schema.decl.pre.hole && contains(s.schema.given().pre, o.lifted)) continue;
    if (const ActionModel* m = currentModel(ctx, o.schema))
      if (contains(m->pre, o.lifted) || contains(m->add, o.lifted)) continue;
    ++tried;
    bool seen = false, cut_short = false;
    for (const std::vector<Literal>& holds : experimentStarts(ctx, o.schema, o.lifted)) {
      if (budget < kTargetedTrials / 2 || ctx.stopRequested()) {
        cut_short = true;
        break;
      }
      StartQuery q =
          startsWhere(o.schema, holds.size() > 1 ? kTargetedTrials / 2 : kTargetedTrials, holds);
      q.partial = o.partial;
      // The situations other actions created first: a pour for IsHalfFull(cup) needs the milk
      // in the hand, which only the end of a Pick trial has (in the physics, random starts
      // with an object in the hand are rare).
      q.created_first = true;
      spend(budget, probe(ctx, q, "achieve " + ctx.domain.toString(needed, set)));
      std::optional<std::size_t> index = indexOf(ctx.schemas[o.schema].space, o.lifted);
      for (const LiftedTrial& t : ctx.lifted(o.schema))
        seen = seen || (index && t.ran() && !t.start[*index] && t.end[*index]);
      if (seen) break;
    }
    if (!seen && !cut_short) ctx.schemas[o.schema].sought_in_vain.push_back(o.lifted);
    if (seen && !enoughOfType(ctx, o, needed, set, budget)) break;  // more next cycle
    if (seen && (proposed = requireAdd(ctx, o.schema, o.lifted, needed, set))) break;
  }
  return proposed;
}

// The model of the schema's trials started where `consumed` was false (experiments first when
// none of them made it true), when that model adds something else: the other way round of a
// toggle, a variant of the verified schema (reinduceWithout, proposeVariant).
std::size_t ContextualProposer::toggledBack(GroundingContext& ctx, std::uint32_t schema,
                                            const Literal& consumed,
                                            const std::vector<ObjectIndex>& partial,
                                            const GroundLiteral& needed, const model::TaskSet& set,
                                            std::size_t& budget) {
  const std::optional<std::size_t> index = indexOf(ctx.schemas[schema].space, consumed);
  if (!index) return 0;
  auto without = [&](bool* made_true) {
    std::vector<std::size_t> ids;
    for (const LiftedTrial& t : ctx.lifted(schema)) {
      if (!t.record->result.realized || t.start[*index]) continue;
      ids.push_back(t.record->id);
      if (t.ran() && t.end[*index]) *made_true = true;
    }
    return ids;
  };
  bool made_true = false;
  std::vector<std::size_t> ids = without(&made_true);
  if (!made_true) {
    std::vector<model::Literal>& probed = ctx.schemas[schema].toggle_probed;
    if (budget < kTargetedTrials || contains(probed, consumed)) return 0;
    probed.push_back(consumed);
    StartQuery q = startsWhere(schema, kTargetedTrials, experimentStarts(ctx, schema, consumed).front());
    q.partial = partial;
    q.created_first = true;
    spend(budget, probe(ctx, q, "achieve " + ctx.domain.toString(needed, set)));
    ids = without(&made_true);
    if (!made_true) return 0;
  }
  return reinduceWithout(ctx, schema, consumed, ids);
}

// Where to try whether a schema's policy makes `wanted` true: starts where it is false and the
// precondition holds (as written, or as the current model has it), then the same with one
// precondition the action does not consume turned around, since another situation may be what
// makes the policy achieve it (put_inside puts a book into an open cabinet, onto a closed one).
std::vector<std::vector<Literal>> ContextualProposer::experimentStarts(
    const GroundingContext& ctx, std::uint32_t schema, const Literal& wanted) const {
  const SchemaState& s = ctx.schemas[schema];
  Literal absent = wanted;
  absent.negated = true;
  std::vector<Literal> pre;
  if (!s.schema.decl.pre.hole) pre = s.schema.given().pre;
  else if (const ActionModel* m = currentModel(ctx, schema)) pre = m->pre;
  pre.erase(std::remove_if(pre.begin(), pre.end(),
                           [&](const Literal& l) { return l.predicate == wanted.predicate; }),
            pre.end());
  std::vector<std::vector<Literal>> out;
  std::vector<Literal> base{absent};
  base.insert(base.end(), pre.begin(), pre.end());
  out.push_back(base);
  if (!s.schema.decl.pre.hole) return out;
  const ActionModel* m = currentModel(ctx, schema);
  for (std::size_t i = 0; i < pre.size(); ++i) {
    if (pre[i].negated || (m && contains(m->del, pre[i]))) continue;
    std::vector<Literal> flipped = base;
    flipped[i + 1].negated = true;
    out.push_back(std::move(flipped));
  }
  return out;
}

// The effect a task needs belongs to a narrower type of one of its parameters (typedEffect):
// the copy of the schema with that type is asked to add it, starting from the trials that fit
// it; the schema keeps what it does elsewhere. A copy is split again by a narrower type
// (PutInside_fixture puts into containers and onto tables: PutInside_container adds In(x, c)).
// nullopt: not such an effect (or its add clause was written, the schema is a variant, or a
// copy of that name exists). A variant is not split: a press learned from starts where the
// switch was off starts a device, not an open oven, and its copy for devices left the ovens
// with no way to start (Cook Meal from absent models, symbolic, seed 24).
std::optional<std::size_t> ContextualProposer::requireAddOfType(GroundingContext& ctx,
                                                                std::uint32_t schema,
                                                                const Literal& lifted,
                                                                const GroundLiteral& needed,
                                                                const model::TaskSet& set) {
  const SchemaState& s = ctx.schemas[schema];
  if (!s.schema.decl.add.hole || s.schema.variant) return std::nullopt;
  std::optional<TypedEffect> e = typedEffect(ctx, schema, lifted);
  if (!e) return std::nullopt;
  const std::string name = s.schema.name(ctx.domain);
  const std::string type = ctx.domain.nameOf(ctx.domain.types[e->type].name);
  std::vector<std::size_t> fitting;
  for (std::size_t id : s.trials) {
    const TrialRecord& r = ctx.log[id];
    const model::ObjectIndex o = r.binding.at(e->param);  // kNone: an extension found none
    if (o != model::kNone && ctx.domain.isSubtype(ctx.taskSet(r.task_set).objects.at(o).type, e->type))
      fitting.push_back(id);
  }
  const std::string param = ctx.domain.nameOf(s.schema.decl.params[e->param].name);
  std::optional<std::uint32_t> copy = addTypedCopy(ctx, schema, e->param, e->type);
  if (!copy) return std::nullopt;
  ctx.trace("typed effect " + e->evidence);
  const std::uint32_t added = *copy;  // `s` dangles from here on
  ctx.schemas[added].trials = std::move(fitting);
  // Its situation may need a parameter of its own: the original's was learned from trials of
  // every type (PutInside's second arm, from the two-arm puts of a bin, while PutInside_bin
  // needs the surface the bin stands on).
  ctx.schemas[added].schema.extensions = 0;
  ctx.refinements.push_back({name, "specialized",
                             ctx.schemas[added].schema.name(ctx.domain) + " (" + param + ": " +
                                 type + ") adds " +
                                 literalText(ctx.domain, ctx.schemas[added].schema.decl, lifted),
                             e->evidence, ctx.cycle});
  return requireAdd(ctx, added, lifted, needed, set);
}

std::size_t ContextualProposer::requireAdd(GroundingContext& ctx, std::uint32_t schema,
                                           const Literal& lifted, const GroundLiteral& needed,
                                           const model::TaskSet& set) {
  if (std::optional<std::size_t> n = requireAddOfType(ctx, schema, lifted, needed, set)) return *n;
  SchemaState& s = ctx.schemas[schema];
  std::vector<Literal> required = s.required_add;
  required.push_back(lifted);
  std::string why;
  std::optional<ActionModel> m;
  std::vector<Refinement> written_changes;  // reported once the model is proposed
  if (s.schema.hasHoles()) {
    m = inducedModel(ctx, schema, required, &why);
  } else {
    // A written model that lacks an effect its policy has: add it, if the trials agree. The adds
    // induced with it replace the written ones: one the trials never showed goes (a pour said to
    // fill the cup, which leaves it half full), and the report says so.
    const ActionModel* current = currentModel(ctx, schema);
    if (!current) return 0;
    Schema as_hole = s.schema;
    as_hole.decl.add.hole = true;
    InductionOptions opt;
    opt.required_add = required;
    opt.relevant = ctx.relevance();
    Induction ind = induce(ctx.domain, as_hole, s.space, ctx.lifted(schema), opt);
    if (!ind.model) return 0;
    m = *current;
    m->add = ind.model->add;
    canonicalize(*m);
    why = "planning needs " + ctx.domain.toString(needed, set);
    const std::string name = s.schema.name(ctx.domain);
    written_changes.push_back({name, "added add effect", literalText(ctx.domain, s.schema.decl, lifted),
                               "a task needs " + ctx.domain.toString(needed, set) +
                                   " and the policy made it true in its trials",
                               ctx.cycle});
    for (const Literal& a : current->add) {
      if (contains(m->add, a)) continue;
      const std::optional<std::size_t> index = indexOf(s.space, a);
      std::size_t from_false = 0, made_true = 0;
      for (const LiftedTrial& t : ctx.lifted(schema)) {
        if (!index || !t.ran() || t.start[*index]) continue;
        ++from_false;
        made_true += t.end[*index];
      }
      written_changes.push_back({name, "removed add effect", literalText(ctx.domain, s.schema.decl, a),
                                 name + " made it true in " + fraction(made_true, from_false) +
                                     " trials that ran through from starts where it was false",
                                 ctx.cycle});
    }
  }
  if (!m) return 0;
  // A model rejected before is not proposed: the literal is not required of the schema then,
  // so that it is asked again once the evidence gives another model (a stale delete learned).
  if (!ctx.propose(schema, *m, "planning needs " + ctx.domain.toString(needed, set))) return 0;
  for (Refinement& r : written_changes) ctx.refinements.push_back(std::move(r));
  ctx.schemas[schema].required_add = required;
  return 1;
}

std::size_t ContextualProposer::useContext(GroundingContext& ctx, const PlanCheck& check,
                                           const FailedTask& f, std::size_t& budget) {
  std::size_t proposed = 0;
  // First the goals a schema's trials made true through a parameter its model does not add them
  // for (the pour into an empty cup, when the model knows the carton it pours from only): that
  // is nearer the task than an achiever of what blocks the modelled one (a full cup, to pour
  // from it), and once that achiever is asked for, the schema cannot add both.
  for (const GroundLiteral& g : f.context.unreachable_goals)
    if (!g.negated) proposed += seekAchiever(ctx, f.task_set, g, budget, true);
  std::vector<GroundLiteral> needed;
  for (const plan::MissingAchiever& m : f.context.missing_achievers) needed.push_back(m.literal);
  for (const GroundLiteral& g : f.context.unreachable_goals) needed.push_back(g);
  for (const GroundLiteral& g : f.context.impossible_goals) needed.push_back(g);
  // Two goals that never hold together: the way to one undoes the other, and no action makes
  // that true again (the banana goes into the fridge through its open door, and IsClosed(fridge)
  // held only at the start; a close learned from doors already shut adds nothing). Of the pair,
  // the literal some model adds already is not sought; the other is.
  for (const auto& [first, second] : f.context.conflicting_goals) {
    needed.push_back(first);
    needed.push_back(second);
  }
  for (const GroundLiteral& g : needed) {
    if (g.negated) continue;
    proposed += seekAchiever(ctx, f.task_set, g, budget);
  }
  for (const plan::MissingAchiever& m : f.context.missing_achievers)
    for (const plan::BlockedAchiever& b : m.blocked_achievers)
      proposed += relax(ctx, check, b.action, b.blocking, f.task_set, budget);
  for (const plan::UnreachablePrecondition& u : f.context.unreachable_preconditions)
    proposed += relax(ctx, check, u.action, u.literal, f.task_set, budget);
  // The closest frontier conditions: what they lack initially is either added by no action
  // (seek an achiever) or a precondition of the next action towards the goal that perhaps is
  // not needed (try that action without it).
  if (proposed == 0)
    for (const plan::FrontierCondition& c : f.context.closest) {
      for (const GroundLiteral& g : c.unmet) {
        if (!c.then.empty()) proposed += relax(ctx, check, c.then.front(), g, f.task_set, budget);
        if (!g.negated) proposed += seekAchiever(ctx, f.task_set, g, budget);
      }
      if (proposed > 0 || budget < kTargetedTrials) break;
    }
  if (proposed == 0) proposed += relaxWhatIf(ctx, check, budget, 1);
  if (proposed == 0) proposed += relaxDeadPreconditions(ctx, budget);
  return proposed;
}

}  // namespace btgc::ground::detail

namespace btgc::ground {

std::unique_ptr<ModelProposer> makeContextualProposer() {
  return std::make_unique<detail::ContextualProposer>();
}

}  // namespace btgc::ground
