#include "compiler/ground/extension.h"

#include <algorithm>

namespace btgc::ground {

using model::Literal;
using model::ObjectIndex;
using model::Term;

namespace {

// Every literal of predicate `p` whose arguments are drawn from `types` (index = parameter) and
// that uses parameter `must` when it is set; `wildcard_at` puts `_` in one position instead.
std::vector<Literal> literalsOf(const model::Domain& domain, model::PredicateId p,
                                const std::vector<model::TypeId>& types,
                                std::optional<std::uint32_t> must, bool one_wildcard) {
  const model::Predicate& pred = domain.predicates[p];
  const std::size_t k = pred.params.size();
  std::vector<Literal> out;
  std::vector<std::uint32_t> choice(k, 0);
  const std::uint32_t options = static_cast<std::uint32_t>(types.size()) + (one_wildcard ? 1 : 0);
  if (k == 0 || options == 0) return out;
  for (;;) {
    Literal lit;
    lit.predicate = p;
    bool ok = true, used_must = !must, distinct = true;
    std::size_t wildcards = 0;
    for (std::size_t i = 0; i < k && ok; ++i) {
      Term t;
      if (choice[i] == types.size()) {
        t.kind = Term::Kind::Wildcard;
        ++wildcards;
      } else {
        t.kind = Term::Kind::Param;
        t.param = choice[i];
        ok = pred.params[i].type.is_object &&
             domain.isSubtype(types[choice[i]], pred.params[i].type.object_type);
        used_must = used_must || (must && choice[i] == *must);
        for (std::size_t j = 0; j < i; ++j)
          distinct = distinct && !(choice[j] == choice[i] && choice[i] != types.size());
      }
      lit.args.push_back(t);
    }
    if (ok && used_must && distinct && wildcards == (one_wildcard ? 1u : 0u)) out.push_back(lit);
    std::size_t i = 0;
    while (i < k && ++choice[i] == options) choice[i++] = 0;
    if (i == k) break;
  }
  return out;
}

}  // namespace

std::optional<ParameterExtension> separatingExtension(const GroundingContext& ctx,
                                                      std::uint32_t schema,
                                                      const std::vector<JudgedTrial>& judged) {
  const model::ActionSchema& decl = ctx.schemas[schema].schema.decl;
  std::vector<const TrialRecord*> good, bad;
  for (const JudgedTrial& j : judged) {
    if (!j.verdict.applicable) continue;
    (j.verdict.consistent ? good : bad).push_back(j.record);
  }
  if (good.size() < 2 || bad.empty()) return std::nullopt;
  std::vector<model::TypeId> types;
  for (const model::Parameter& p : decl.params) {
    if (!p.type.is_object) return std::nullopt;
    types.push_back(p.type.object_type);
  }
  const auto added = static_cast<std::uint32_t>(types.size());

  // The object a pattern names at the start of a trial: the only one not bound already.
  auto objectOf = [&](const Pattern& pattern, const TrialRecord& r) -> std::optional<ObjectIndex> {
    const model::TaskSet& set = ctx.taskSet(r.task_set);
    std::optional<ObjectIndex> found;
    std::size_t position = 0;
    for (std::size_t i = 0; i < pattern.args.size(); ++i)
      if (pattern.args[i].kind == Term::Kind::Wildcard) position = i;
    for (const Atom& a : r.result.start.atoms()) {
      if (!ctx.relevant(r.task_set, a) || !matches(pattern, a, r.binding, ctx.domain, set)) continue;
      ObjectIndex o = a.args[position];
      if (std::find(r.binding.begin(), r.binding.end(), o) != r.binding.end()) continue;
      if (found && *found != o) return std::nullopt;  // more than one: not a function of the start
      found = o;
    }
    return found;
  };
  auto holdsWith = [&](const Literal& lit, const TrialRecord& r, ObjectIndex o) {
    std::vector<ObjectIndex> binding = r.binding;
    binding.push_back(o);
    const model::TaskSet& set = ctx.taskSet(r.task_set);
    std::optional<Atom> atom = groundLiteral(lit, binding, ctx.domain, set);
    return atom && ctx.relevant(r.task_set, *atom) && r.result.start.holds(*atom);
  };

  std::optional<ParameterExtension> best;
  for (model::PredicateId p = 0; p < ctx.domain.predicates.size(); ++p) {
    if (p >= ctx.vocabulary.size() || !ctx.vocabulary[p]) continue;
    for (const Literal& pattern : literalsOf(ctx.domain, p, types, std::nullopt, true)) {
      // The pattern names an object in most consistent trials, more than half (a trial's start
      // may relate it only by atoms of a kind the author never speaks of: a cup stacked on a
      // carton, the bin on a lego in 4 of Storage's 11).
      std::vector<const TrialRecord*> named;
      std::vector<ObjectIndex> good_objects;
      for (const TrialRecord* r : good)
        if (std::optional<ObjectIndex> o = objectOf(pattern, *r)) {
          named.push_back(r);
          good_objects.push_back(*o);
        }
      if (named.size() < 2 || 2 * named.size() <= good.size()) continue;
      // The new parameter's type: the pattern's predicate parameter at the `_`.
      std::vector<model::TypeId> extended = types;
      for (std::size_t i = 0; i < pattern.args.size(); ++i)
        if (pattern.args[i].kind == Term::Kind::Wildcard)
          extended.push_back(ctx.domain.predicates[p].params[i].type.object_type);
      Literal own = pattern;  // the pattern itself over the new parameter
      for (Term& t : own.args)
        if (t.kind == Term::Kind::Wildcard) {
          t.kind = Term::Kind::Param;
          t.param = added;
        }
      for (model::PredicateId q = 0; q < ctx.domain.predicates.size(); ++q) {
        if (q >= ctx.vocabulary.size() || !ctx.vocabulary[q]) continue;
        for (const Literal& condition : literalsOf(ctx.domain, q, extended, added, false)) {
          if (sameLiteral(condition, own)) continue;
          bool everywhere = true;
          for (std::size_t i = 0; i < named.size() && everywhere; ++i)
            everywhere = holdsWith(condition, *named[i], good_objects[i]);
          if (!everywhere) continue;
          std::size_t separated = 0;
          for (const TrialRecord* r : bad) {
            std::optional<ObjectIndex> o = objectOf(pattern, *r);
            separated += o && !holdsWith(condition, *r, *o);
          }
          if (separated == 0 || (best && separated <= best->separated)) continue;
          best = ParameterExtension{pattern, condition, named.size(), bad.size(), separated};
        }
      }
    }
  }
  return best;
}

}  // namespace btgc::ground
