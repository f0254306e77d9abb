#include "compiler/ground/contrast.h"

#include <algorithm>
#include <map>
#include <optional>

namespace btgc::ground {

using model::Literal;
using model::ObjectIndex;
using model::Term;

std::vector<JudgedTrial> judgeTrials(const GroundingContext& ctx, std::uint32_t schema,
                                     const ActionModel& model,
                                     const std::vector<std::size_t>& trial_ids) {
  std::vector<JudgedTrial> out;
  const model::ActionSchema& decl = ctx.schemas.at(schema).schema.decl;
  for (std::size_t id : trial_ids) {
    const TrialRecord& r = ctx.log.at(id);
    out.push_back({&r, judge(ctx.domain, decl, model, r, ctx.relevance())});
  }
  return out;
}

namespace {

// The atom as a pattern over the parameters: bound objects become parameters (where the type
// fits), the others `_`; nullopt when the atom names no parameter.
std::optional<Literal> patternOver(const model::Domain& domain, const model::ActionSchema& decl,
                                   const Atom& a, const std::vector<ObjectIndex>& binding) {
  const model::Predicate& pred = domain.predicates.at(a.predicate);
  Literal p;
  p.predicate = a.predicate;
  bool bound = false;
  for (std::size_t i = 0; i < a.args.size(); ++i) {
    auto it = std::find(binding.begin(), binding.end(), a.args[i]);
    if (it != binding.end() && domain.isSubtype(decl.params[it - binding.begin()].type.object_type,
                                                pred.params[i].type.object_type)) {
      p.args.push_back(Term{Term::Kind::Param, static_cast<std::uint32_t>(it - binding.begin()), {}});
      bound = true;
    } else {
      p.args.push_back(Term{Term::Kind::Wildcard, 0, {}});
    }
  }
  if (!bound) return std::nullopt;
  return p;
}

}  // namespace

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
  for (const JudgedTrial& j : judged) {
    if (!j.verdict.consistent) continue;
    const model::TaskSet& set = ctx.taskSet(j.record->task_set);
    std::map<std::string, bool> seen_here;
    for (const Atom& a : j.verdict.undeclared_deletes) {
      std::optional<Literal> p = patternOver(ctx.domain, decl, a, j.record->binding);
      if (!p) continue;
      std::string key = literalText(ctx.domain, decl, *p);
      if (seen_here[key]) continue;
      seen_here[key] = true;
      Count& c = counts[key];
      c.pattern = *p;
      ++c.deleted;
      if (c.example.empty()) c.example = atomText(ctx.domain, set, a);
    }
    // Opportunities: the pattern matched an atom at the start (whether or not it was deleted)
    // that the model does not speak of already (InReach(r, s2), which it deletes, is none for
    // InReach(r, _)).
    std::vector<Atom> declared =
        groundClause(ctx.domain, set, model.del, j.record->binding, j.record->result.start);
    for (const Atom& a : groundClause(ctx.domain, set, model.add, j.record->binding, j.record->result.start))
      declared.push_back(a);
    for (auto& [key, c] : counts) {
      if (seen_here.count(key)) {
        ++c.opportunities;
        continue;
      }
      for (const Atom& a : j.record->result.start.atoms())
        if (matches(c.pattern, a, j.record->binding, ctx.domain, set) &&
            std::find(declared.begin(), declared.end(), a) == declared.end()) {
          ++c.opportunities;
          break;
        }
    }
  }
  // A delete must not contradict what the consistent trials kept: a pattern whose `_` also
  // matches an atom that stayed true (InReach(_, x) when the holding arm still reaches x) says
  // more than the language can, and is left out.
  auto contradicted = [&](const Literal& pattern) {
    for (const JudgedTrial& j : judged) {
      if (!j.verdict.consistent) continue;
      const model::TaskSet& set = ctx.taskSet(j.record->task_set);
      std::vector<Atom> adds = groundClause(ctx.domain, set, model.add, j.record->binding,
                                            j.record->result.end);
      for (const Atom& a : j.record->result.end.atoms())
        if (matches(pattern, a, j.record->binding, ctx.domain, set) &&
            ctx.relevant(j.record->task_set, a) && !std::binary_search(adds.begin(), adds.end(), a))
          return true;
    }
    return false;
  };
  std::vector<StaleBelief> out;
  for (auto& [key, c] : counts) {
    if (c.deleted < 2 || c.deleted * 10 < c.opportunities * 6) continue;
    if (contains(model.del, c.pattern) || contradicted(c.pattern)) continue;
    out.push_back({c.pattern, c.deleted, c.opportunities, c.example});
  }
  return out;
}

std::string fraction(std::size_t a, std::size_t b) {
  return std::to_string(a) + "/" + std::to_string(b);
}

namespace {

bool mentionsPredicate(const ActionModel& m, model::PredicateId p) {
  for (const auto* clause : {&m.pre, &m.add, &m.del})
    for (const Literal& l : *clause)
      if (l.predicate == p) return true;
  return false;
}

}  // namespace

std::vector<ConditionalEffect> conditionalEffects(const GroundingContext& ctx, std::uint32_t schema,
                                                  const ActionModel& model) {
  std::vector<ConditionalEffect> out;
  const model::ActionSchema& decl = ctx.schemas.at(schema).schema.decl;
  std::vector<std::size_t> ids;
  for (std::size_t id : ctx.schemas.at(schema).trials)
    if (ctx.log.at(id).result.realized && ctx.log.at(id).result.policy_succeeded) ids.push_back(id);
  const std::vector<JudgedTrial> judged = judgeTrials(ctx, schema, model, ids);
  // Whether an object the binding does not name matches the pattern's `_` at the trial's start.
  auto otherMatches = [&](const Literal& pattern, const JudgedTrial& j) -> std::optional<Atom> {
    const model::TaskSet& set = ctx.taskSet(j.record->task_set);
    const std::vector<ObjectIndex>& binding = j.record->binding;
    for (const Atom& a : j.record->result.start.atoms()) {
      if (!matches(pattern, a, binding, ctx.domain, set) || !ctx.relevant(j.record->task_set, a))
        continue;
      bool other = true;
      for (std::size_t i = 0; i < pattern.args.size(); ++i)
        if (pattern.args[i].kind == Term::Kind::Wildcard &&
            std::find(binding.begin(), binding.end(), a.args[i]) != binding.end())
          other = false;
      if (other) return a;
    }
    return std::nullopt;
  };
  for (const Literal& add : model.add) {
    if (add.negated || hasWildcard(add)) continue;
    std::vector<const JudgedTrial*> met, unmet;
    for (const JudgedTrial& j : judged) {
      if (!j.verdict.applicable) continue;
      const model::TaskSet& set = ctx.taskSet(j.record->task_set);
      std::optional<Atom> g = groundLiteral(add, j.record->binding, ctx.domain, set);
      if (!g || !ctx.relevant(j.record->task_set, *g)) continue;
      (j.record->result.end.holds(*g) ? met : unmet).push_back(&j);
    }
    if (met.size() < 2 || unmet.size() < 2) continue;
    // Candidate patterns: atoms of a failure's start over one of the effect's parameters and an
    // object the action does not bind.
    std::map<std::string, Literal> candidates;
    for (const JudgedTrial* j : unmet)
      for (const Atom& a : j->record->result.start.atoms()) {
        std::optional<Literal> p = patternOver(ctx.domain, decl, a, j->record->binding);
        if (!p || !hasWildcard(*p)) continue;
        bool over_effect = false;
        for (const Term& t : p->args)
          for (const Term& e : add.args)
            over_effect = over_effect || (t.kind == Term::Kind::Param && e.kind == Term::Kind::Param &&
                                          t.param == e.param);
        if (over_effect) candidates.emplace(literalText(ctx.domain, decl, *p), *p);
      }
    for (const auto& [text, pattern] : candidates) {
      std::optional<Atom> example;
      bool separates = true;
      for (const JudgedTrial* j : unmet) {
        std::optional<Atom> a = otherMatches(pattern, *j);
        if (!a) separates = false;
        if (!example && a) example = a;
      }
      for (const JudgedTrial* j : met) separates = separates && !otherMatches(pattern, *j);
      if (!separates) continue;
      const model::TaskSet& set = ctx.taskSet(unmet.front()->record->task_set);
      out.push_back({add, pattern,
                     ctx.domain.nameOf(decl.name) + " ended with " + literalText(ctx.domain, decl, add) +
                         " in " + fraction(met.size(), met.size()) + " trials where no object it does" +
                         " not bind was " + text + " at the start, and in 0/" +
                         std::to_string(unmet.size()) + " where one was (" +
                         atomText(ctx.domain, set, *example) +
                         "): the effect depends on an object the action does not name"});
      break;
    }
  }
  return out;
}

std::optional<TypedEffect> typedEffect(const GroundingContext& ctx, std::uint32_t schema,
                                      const Literal& effect, std::size_t min_added) {
  const model::ActionSchema& decl = ctx.schemas.at(schema).schema.decl;
  struct Outcome {
    const TrialRecord* record;
    bool added;
  };
  std::vector<Outcome> outcomes;  // trials that ran through from a start where it was false
  for (std::size_t id : ctx.schemas.at(schema).trials) {
    const TrialRecord& r = ctx.log.at(id);
    if (!r.result.realized || !r.result.policy_succeeded) continue;
    std::optional<Atom> g = groundLiteral(effect, r.binding, ctx.domain, ctx.taskSet(r.task_set));
    // Not only relevant atoms: In(x, table) is of no kind a task set mentions, and that the policy
    // never makes it true is the evidence.
    if (!g || r.result.start.holds(*g) == !effect.negated) continue;
    outcomes.push_back({&r, r.result.end.holds(*g) == !effect.negated});
  }
  auto typeOf = [&](const Outcome& o, std::uint32_t p) {
    return ctx.taskSet(o.record->task_set).objects.at(o.record->binding.at(p)).type;
  };
  std::optional<TypedEffect> best;
  for (const Term& term : effect.args) {
    if (term.kind != Term::Kind::Param || !decl.params[term.param].type.is_object) continue;
    const std::uint32_t p = term.param;
    // The narrowest type every trial that achieved the effect bound to p.
    std::optional<model::TypeId> common;
    for (const Outcome& o : outcomes) {
      if (!o.added) continue;
      model::TypeId t = typeOf(o, p);
      if (common)
        while (t != model::kNone && !ctx.domain.isSubtype(*common, t)) t = ctx.domain.types[t].parent;
      common = t;
    }
    const model::TypeId declared = decl.params[p].type.object_type;
    if (!common || *common == model::kNone || *common == declared) continue;
    TypedEffect e;
    e.param = p;
    e.type = *common;
    for (const Outcome& o : outcomes) {
      if (ctx.domain.isSubtype(typeOf(o, p), *common)) {
        ++e.of_type;
        e.added += o.added;
      } else {
        ++e.others;
      }
    }
    // The other types had a fair chance: an effect seen from a few starts of one type only
    // (Clear(s) after picks from an appliance that held nothing else) is no type's effect.
    if (e.added < min_added || e.others < 4) continue;
    if (!best || e.added * best->of_type > best->added * e.of_type) best = e;
  }
  if (best) {
    best->evidence = ctx.domain.nameOf(decl.name) + " made " + literalText(ctx.domain, decl, effect) +
                     " true in " + fraction(best->added, best->of_type) + " trials where " +
                     ctx.domain.nameOf(decl.params[best->param].name) + " was a " +
                     ctx.domain.nameOf(ctx.domain.types[best->type].name) + " and in 0/" +
                     std::to_string(best->others) + " where it was not";
  }
  return best;
}

bool breaksWhileRunning(const GroundingContext& ctx, const ActionModel& model, const Literal& literal,
                        const std::vector<const TrialRecord*>& trials) {
  if (literal.negated) return false;  // a tree watches positive conditions (consistency.cpp)
  for (const TrialRecord* r : trials) {
    const std::optional<Atom> a = groundLiteral(literal, r->binding, ctx.domain, ctx.taskSet(r->task_set));
    if (a && brokenBeforeEffects(ctx.domain, model, *r, *a, ctx.relevance())) return true;
  }
  return false;
}

std::vector<PreconditionEvidence> missingPreconditions(const GroundingContext& ctx,
                                                       std::uint32_t schema,
                                                       const ActionModel& model,
                                                       const std::vector<JudgedTrial>& judged,
                                                       bool every_failure) {
  std::vector<PreconditionEvidence> out;
  const SchemaState& s = ctx.schemas.at(schema);
  const model::ActionSchema& decl = s.schema.decl;
  std::vector<const JudgedTrial*> good, bad;
  for (const JudgedTrial& j : judged) {
    if (!j.verdict.applicable) continue;
    (j.verdict.consistent ? good : bad).push_back(&j);
  }
  if (bad.empty() || decl.params.empty()) return out;
  // A contrast needs a few consistent trials; with one or none, some literal separates them from
  // the failures by chance. Then only the model's own word makes a hypothesis: literals it
  // deletes without requiring (so it expects them to hold), one of which was false at the start
  // of each failure. The refined model's verification tests them from starts where they hold.
  // (A two-arm action whose second grasp is rare in random starts may fail in every trial for
  // want of it.)
  const bool thin = good.size() < 2;
  std::string lifted_head = ctx.domain.nameOf(decl.name) + "(";
  for (std::size_t i = 0; i < decl.params.size(); ++i)
    lifted_head += (i ? ", " : "") + ctx.domain.nameOf(decl.params[i].name);
  lifted_head += ")";
  ActionModel next = model;
  // ---- missing preconditions: contrast the starts of consistent and inconsistent trials
  {
    const LiteralSpace& space = s.space;
    std::vector<std::vector<bool>> start_good, start_bad;
    auto liftedStart = [&](const JudgedTrial* j) {
      return lift(ctx.domain, decl, space, *j->record, ctx.relevance()).start;
    };
    for (const JudgedTrial* j : good) start_good.push_back(liftedStart(j));
    for (const JudgedTrial* j : bad) start_bad.push_back(liftedStart(j));
    std::vector<const TrialRecord*> good_records;
    for (const JudgedTrial* j : good) good_records.push_back(j->record);
    auto brokenWhileRunning = [&](const Literal& cand) {
      return breaksWhileRunning(ctx, next, cand, good_records);
    };
    std::vector<bool> excluded(bad.size(), false);
    for (;;) {
      const auto left = static_cast<std::size_t>(std::count(excluded.begin(), excluded.end(), false));
      if (left == 0) break;
      struct Choice {
        std::size_t literal = 0;
        bool negated = false;
        std::size_t removes = 0;
        int preference = 0;
      };
      std::optional<Choice> best;
      for (std::size_t l = 0; l < space.literals.size(); ++l) {
        for (bool negated : {false, true}) {
          Literal cand = space.literals[l];
          cand.negated = negated;
          if (contains(next.pre, cand) || requiresOwnEffect(next, cand) || brokenWhileRunning(cand))
            continue;
          if (thin && (negated || !contains(next.del, cand))) continue;
          bool all_good = std::all_of(start_good.begin(), start_good.end(),
                                      [&](const std::vector<bool>& st) { return st[l] != negated; });
          if (!all_good) continue;
          std::size_t removes = 0;
          for (std::size_t b = 0; b < bad.size(); ++b)
            if (!excluded[b] && start_bad[b][l] == negated) ++removes;
          if (removes == 0) continue;
          // Positive literals first (a negated one is a last resort), then literals of
          // predicates the model already talks about, then the one that explains the most.
          int preference = (negated ? 0 : 4) + (mentionsPredicate(next, cand.predicate) ? 2 : 0);
          if (!best || preference > best->preference ||
              (preference == best->preference && removes > best->removes))
            best = Choice{l, negated, removes, preference};
        }
      }
      if (!best) break;
      Literal lit = space.literals[best->literal];
      lit.negated = best->negated;
      // The evidence over every applicable trial.
      std::size_t with = 0, with_ok = 0, without = 0, without_ok = 0;
      for (std::size_t g = 0; g < good.size(); ++g) {
        bool holds = start_good[g][best->literal] != best->negated;
        (holds ? with : without) += 1;
        (holds ? with_ok : without_ok) += 1;
      }
      for (std::size_t b = 0; b < bad.size(); ++b) {
        bool holds = start_bad[b][best->literal] != best->negated;
        (holds ? with : without) += 1;
        if (holds) continue;
        excluded[b] = true;
      }
      next.pre.push_back(lit);
      std::string text = literalText(ctx.domain, decl, lit);
      std::string evidence = lifted_head + " ended consistent in " + fraction(with_ok, with) +
                             " trials where " + text + " held at the start and in " +
                             fraction(without_ok, without) + " where it did not";
      if (thin) evidence += "; the model deletes " + text + " without requiring it";
      out.push_back({lit, evidence});
    }
    // On thin evidence, only literals that together were false at the start of every failure
    // (the second arm's grip in some, the surface's being clear in the others).
    if ((thin || every_failure) && std::count(excluded.begin(), excluded.end(), false) > 0)
      out.clear();
  }

  return out;
}

std::vector<PreconditionEvidence> typedPreconditions(const GroundingContext& ctx,
                                                     std::uint32_t schema, const ActionModel& model,
                                                     const std::vector<JudgedTrial>& judged,
                                                     bool every_failure) {
  const model::ActionSchema& decl = ctx.schemas.at(schema).schema.decl;
  auto typeOf = [&](const JudgedTrial& j, std::uint32_t p) {
    return ctx.taskSet(j.record->task_set).objects.at(j.record->binding.at(p)).type;
  };
  for (std::uint32_t p = 0; p < decl.params.size(); ++p) {
    if (!decl.params[p].type.is_object) continue;
    // The narrowest type every failure bound to p.
    std::optional<model::TypeId> common;
    for (const JudgedTrial& j : judged) {
      if (!j.verdict.applicable || j.verdict.consistent) continue;
      model::TypeId t = typeOf(j, p);
      if (common)
        while (t != model::kNone && !ctx.domain.isSubtype(*common, t)) t = ctx.domain.types[t].parent;
      common = t;
    }
    if (!common || *common == model::kNone || *common == decl.params[p].type.object_type) continue;
    std::vector<JudgedTrial> of_type;
    std::size_t others = 0;
    for (const JudgedTrial& j : judged) {
      if (!j.verdict.applicable) continue;
      if (ctx.domain.isSubtype(typeOf(j, p), *common)) {
        of_type.push_back(j);
      } else {
        ++others;  // consistent: every failure bound a `common`
      }
    }
    // One consistent trial of another type is enough to ask: the relaxation that frees the other
    // types runs trials of its own from starts where the literal is false.
    const auto consistent_of_type = static_cast<std::size_t>(std::count_if(
        of_type.begin(), of_type.end(), [](const JudgedTrial& j) { return j.verdict.consistent; }));
    if (others == 0 || consistent_of_type < 2) continue;
    // A hypothesis on part of the evidence: only positive literals (from four drives away from
    // fixtures, not Clear(s) said "drive only to a surface something stands on").
    std::vector<PreconditionEvidence> found =
        missingPreconditions(ctx, schema, model, of_type, every_failure);
    if (found.empty() || std::any_of(found.begin(), found.end(), [](const PreconditionEvidence& e) {
          return e.literal.negated;
        }))
      continue;
    const std::string param = ctx.domain.nameOf(decl.params[p].name);
    for (PreconditionEvidence& e : found)
      e.evidence += " (of the trials where " + param + " was a " +
                    ctx.domain.nameOf(ctx.domain.types[*common].name) + "; the " +
                    std::to_string(others) + " where it was another type were all consistent)";
    return found;
  }
  return {};
}

}  // namespace btgc::ground
