#include "compiler/ground/induce.h"

#include <algorithm>
#include <map>

#include "compiler/ground/consistency.h"

namespace btgc::ground {

using model::Literal;
using model::Term;
using Bits = std::vector<bool>;

namespace {

// A change on exactly one object the action does not bind: the pattern an extra parameter of
// a derived schema would bind.
bool singleWildcard(const Pattern& p) { return wildcardCount(p) == 1; }

// The effect signature a trial is grouped by.
struct Signature {
  Bits made_true, made_false;
  std::vector<Pattern> unbound_added, unbound_deleted;
  bool operator<(const Signature& o) const {
    if (made_true != o.made_true) return made_true < o.made_true;
    if (made_false != o.made_false) return made_false < o.made_false;
    auto less = [](const std::vector<Pattern>& a, const std::vector<Pattern>& b) {
      return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), literalLess);
    };
    if (less(unbound_added, o.unbound_added) || less(o.unbound_added, unbound_added))
      return less(unbound_added, o.unbound_added);
    return less(unbound_deleted, o.unbound_deleted);
  }
};

std::vector<Pattern> sortedUnique(std::vector<Pattern> v) {
  std::sort(v.begin(), v.end(), literalLess);
  v.erase(std::unique(v.begin(), v.end(), sameLiteral), v.end());
  return v;
}

Signature signatureOf(const LiftedTrial& t) {
  Signature s;
  s.made_true.resize(t.start.size());
  s.made_false.resize(t.start.size());
  for (std::size_t i = 0; i < t.start.size(); ++i) {
    s.made_true[i] = !t.start[i] && t.end[i];
    s.made_false[i] = t.start[i] && !t.end[i];
  }
  s.unbound_added = sortedUnique(t.unbound_added);
  s.unbound_deleted = sortedUnique(t.unbound_deleted);
  return s;
}

std::vector<Pattern> intersect(const std::vector<Pattern>& a, const std::vector<Pattern>& b) {
  std::vector<Pattern> out;
  for (const Pattern& p : a)
    if (contains(b, p)) out.push_back(p);
  return out;
}

// The model a focus set supports, over the space; nullopt when the set is incoherent (a
// precondition that some trials keep and others lose).
struct Learned {
  ActionModel model;
  std::vector<Pattern> unbound_deletes, unbound_adds;
};

std::optional<Learned> learn(const model::Domain& domain, const Schema& schema,
                             const LiteralSpace& space, const std::vector<LiftedTrial>& trials,
                             const std::vector<std::size_t>& focus, const Relevance& relevant) {
  const std::size_t n = space.literals.size();
  Bits pre(n, true), end_all(n, true), end_none(n, true), made_true(n, false), made_false(n, false);
  std::vector<Pattern> unbound_del, unbound_add;
  bool first = true;
  for (std::size_t f : focus) {
    const LiftedTrial& t = trials[f];
    for (std::size_t i = 0; i < n; ++i) {
      pre[i] = pre[i] && t.start[i];
      end_all[i] = end_all[i] && t.end[i];
      end_none[i] = end_none[i] && !t.end[i];
      made_true[i] = made_true[i] || (!t.start[i] && t.end[i]);
      made_false[i] = made_false[i] || (t.start[i] && !t.end[i]);
    }
    unbound_del = first ? sortedUnique(t.unbound_deleted) : intersect(unbound_del, t.unbound_deleted);
    unbound_add = first ? sortedUnique(t.unbound_added) : intersect(unbound_add, t.unbound_added);
    first = false;
  }
  Learned out;
  for (std::size_t i = 0; i < n; ++i) {
    bool del = end_none[i] && made_false[i];
    if (pre[i] && !del && !end_all[i]) return std::nullopt;  // kept by some, lost by others
    // A delete keeps its atom in pre: trials in which the deleted atom was already false are a
    // different situation (a binding that names the wrong support, say), not more evidence.
    if (del && !pre[i]) return std::nullopt;
    if (pre[i]) out.model.pre.push_back(space.literals[i]);
    if (end_all[i] && made_true[i]) out.model.add.push_back(space.literals[i]);
    if (del) out.model.del.push_back(space.literals[i]);
  }
  // Clauses the user wrote stay as written.
  ActionModel given = schema.given();
  if (!schema.decl.pre.hole) out.model.pre = given.pre;
  if (!schema.decl.add.hole) out.model.add = given.add;
  if (!schema.decl.del.hole) out.model.del = given.del;
  // ... but not a delete the policy broke while it ran, before its add effects held (a door
  // that leaves "open" half-way through a close, long before it reads closed): a reactive tree
  // watching it would halt the action (consistency.h). The contrast finds what it needs instead.
  if (schema.decl.pre.hole) {
    const Relevance all = relevant ? relevant : Relevance([](std::uint32_t, const Atom&) { return true; });
    std::vector<Literal> broken;
    for (const Literal& l : out.model.pre) {
      if (l.negated || !contains(out.model.del, l)) continue;
      for (std::size_t f : focus) {
        const TrialRecord& r = *trials[f].record;
        const std::optional<Atom> a =
            groundLiteral(l, trials[f].binding, domain, domain.task_sets.at(r.task_set));
        if (a && brokenBeforeEffects(domain, out.model, r, *a, all)) {
          broken.push_back(l);
          break;
        }
      }
    }
    for (const Literal& l : broken) erase(out.model.pre, l);
  }
  canonicalize(out.model);
  out.unbound_deletes = unbound_del;
  out.unbound_adds = unbound_add;
  return out;
}

bool startSatisfies(const LiteralSpace& space, const LiftedTrial& t, const ActionModel& m) {
  return satisfiesLifted(space, t.start, m.pre);
}

}  // namespace

std::optional<Literal> displacedParameter(const model::Domain& domain,
                                          const model::ActionSchema& schema,
                                          const ActionModel& model, const Pattern& pattern) {
  std::size_t position = pattern.args.size();
  for (std::size_t i = 0; i < pattern.args.size(); ++i)
    if (pattern.args[i].kind == Term::Kind::Wildcard) position = i;
  if (position == pattern.args.size()) return std::nullopt;
  const model::ParamType& slot = domain.predicates.at(pattern.predicate).params.at(position).type;
  if (!slot.is_object) return std::nullopt;
  auto named = [&](std::uint32_t p) {
    for (const auto* clause : {&model.add, &model.del})
      for (const Literal& l : *clause)
        for (const Term& t : l.args)
          if (t.kind == Term::Kind::Param && t.param == p) return true;
    return false;
  };
  for (std::uint32_t p = 0; p < schema.params.size(); ++p) {
    const model::ParamType& type = schema.params[p].type;
    if (!type.is_object || !domain.isSubtype(type.object_type, slot.object_type) || named(p))
      continue;
    bool distinct = true;
    for (const Term& t : pattern.args)
      distinct = distinct && !(t.kind == Term::Kind::Param && t.param == p);
    if (!distinct) continue;
    Literal own = pattern;
    own.args[position].kind = Term::Kind::Param;
    own.args[position].param = p;
    return own;
  }
  return std::nullopt;
}

bool endFits(const model::Domain& domain, const model::ActionSchema& schema,
             const LiteralSpace& space, const LiftedTrial& trial, const ActionModel& model,
             const Relevance& relevant) {
  const TrialRecord& r = *trial.record;
  const model::TaskSet& set = domain.task_sets.at(r.task_set);
  auto deleted = [&](const Literal& lit) {
    for (const Literal& d : model.del)
      if (sameLiteral(d, lit)) return true;
    return false;
  };
  for (const Literal& lit : model.add) {
    std::optional<std::size_t> i = indexOf(space, lit);
    if (i && !trial.end[*i]) return false;
  }
  for (const Literal& lit : model.pre) {
    if (lit.negated || deleted(lit) || contains(model.add, lit)) continue;
    std::optional<std::size_t> i = indexOf(space, lit);
    if (i && !trial.end[*i]) return false;
  }
  for (const Literal& lit : model.del) {
    if (contains(model.add, lit)) continue;
    if (!hasWildcard(lit)) {
      std::optional<std::size_t> i = indexOf(space, lit);
      if (i && trial.end[*i]) return false;
      continue;
    }
    // A wildcard delete: no matching atom may be true at the end unless the model adds it.
    for (const Atom& a : r.result.end.atoms()) {
      if (!matches(lit, a, trial.binding, domain, set)) continue;
      if (relevant && !relevant(r.task_set, a)) continue;
      bool added = false;
      for (const Literal& add : model.add) {
        std::optional<Atom> g = groundLiteral(add, trial.binding, domain, set);
        added = added || (g && *g == a);
      }
      if (!added) return false;
    }
  }
  (void)schema;
  return true;
}

Induction induce(const model::Domain& domain, const Schema& schema, const LiteralSpace& space,
                 const std::vector<LiftedTrial>& trials, const InductionOptions& options) {
  Induction out;
  const ActionModel given = schema.given();
  // Trials that ran through and, when the user fixed pre, started where it holds.
  std::vector<std::size_t> eligible;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    if (!trials[i].ran()) continue;
    if (!schema.decl.pre.hole && !startSatisfies(space, trials[i], given)) continue;
    eligible.push_back(i);
  }
  std::map<Signature, std::vector<std::size_t>> groups;
  for (std::size_t i : eligible)
    if (trials[i].changed()) groups[signatureOf(trials[i])].push_back(i);
  if (groups.empty()) {
    out.why = eligible.empty() ? "no trial ran through" : "no trial changed anything";
    return out;
  }

  // Groups, largest first (ties: earliest trial), as seeds.
  std::vector<std::vector<std::size_t>> ordered;
  for (auto& [sig, members] : groups) ordered.push_back(members);
  std::stable_sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) {
    return a.size() != b.size() ? a.size() > b.size() : a.front() < b.front();
  });

  auto addsRequired = [&](const ActionModel& m) {
    for (const Literal& r : options.required_add)
      if (!contains(m.add, r)) return false;
    return true;
  };
  auto evaluate = [&](const ActionModel& m, std::size_t& covered, std::vector<std::size_t>& bad) {
    covered = 0;
    bad.clear();
    for (std::size_t i : eligible) {
      if (!startSatisfies(space, trials[i], m)) continue;
      ++covered;
      if (!endFits(domain, schema.decl, space, trials[i], m, options.relevant)) bad.push_back(i);
    }
  };

  struct Candidate {
    Learned learned;
    std::vector<std::size_t> focus;
    std::size_t covered = 0;
    std::vector<std::size_t> bad;
  };
  std::optional<Candidate> best;
  auto wildcards = [](const Candidate& c) {
    return std::count_if(c.learned.model.del.begin(), c.learned.model.del.end(), hasWildcard) +
           static_cast<long>(c.learned.unbound_deletes.size());
  };
  // Parameters the model never mentions: a binding that names the wrong support is as good as
  // any, which is what trials from such bindings learn.
  auto unused = [&](const Candidate& c) {
    std::vector<bool> used(schema.decl.params.size(), false);
    for (const auto* clause : {&c.learned.model.pre, &c.learned.model.add, &c.learned.model.del})
      for (const Literal& l : *clause)
        for (const Term& t : l.args)
          if (t.kind == Term::Kind::Param && t.param < used.size()) used[t.param] = true;
    return std::count(used.begin(), used.end(), false);
  };
  // A schema derived from a policy template may still gain a parameter: a change on one object
  // it does not bind, in every focus trial (On(x, _) for a grasp), is what says which.
  const bool extendable = schema.extendable();
  auto extension = [&](const Learned& l, const Pattern& p) {
    return singleWildcard(p) && !displacedParameter(domain, schema.decl, l.model, p);
  };
  auto extensions = [&](const Learned& l) {
    auto of = [&](const Pattern& p) { return extension(l, p); };
    return std::count_if(l.unbound_deletes.begin(), l.unbound_deletes.end(), of) +
           std::count_if(l.unbound_adds.begin(), l.unbound_adds.end(), of);
  };
  // No contradictions first; then models that use every parameter and bind their effects to
  // them (a change on an object the action does not name explains less, unless it can become a
  // parameter); then the model that covers the most trials.
  // A model that only deletes plans nothing: one that says what the policy achieves comes first
  // even if a few trials contradict it (a grasp of x, though a few grasps took the block lying
  // on x): verification finds those trials again and refinement adds what separates them. Among
  // the rest, a contradiction costs two covered trials.
  auto score = [](const Candidate& c) { return long(c.covered) - 2 * long(c.bad.size()); };
  auto better = [&](const Candidate& a, const Candidate& b) {
    if (a.learned.model.add.empty() != b.learned.model.add.empty()) return b.learned.model.add.empty();
    if (a.bad.empty() != b.bad.empty() && score(a) != score(b)) return score(a) > score(b);
    if (a.bad.size() != b.bad.size()) return a.bad.size() < b.bad.size();
    if (unused(a) != unused(b)) return unused(a) < unused(b);
    if (extendable && extensions(a.learned) != extensions(b.learned))
      return extensions(a.learned) > extensions(b.learned);
    if (wildcards(a) != wildcards(b)) return wildcards(a) < wildcards(b);
    if (a.covered != b.covered) return a.covered > b.covered;
    return a.learned.model.add.size() > b.learned.model.add.size();
  };

  for (std::size_t seed = 0; seed < ordered.size(); ++seed) {
    std::vector<std::size_t> focus = ordered[seed];
    std::optional<Learned> learned = learn(domain, schema, space, trials, focus, options.relevant);
    if (!learned || (learned->model.add.empty() && learned->model.del.empty())) continue;
    if (!addsRequired(learned->model)) continue;
    // Merge other groups in while the add effects stay and nothing new contradicts.
    for (std::size_t other = 0; other < ordered.size(); ++other) {
      if (other == seed) continue;
      std::vector<std::size_t> merged = focus;
      merged.insert(merged.end(), ordered[other].begin(), ordered[other].end());
      std::optional<Learned> next = learn(domain, schema, space, trials, merged, options.relevant);
      if (!next || next->model.add.size() != learned->model.add.size() ||
          !addsRequired(next->model) || (extendable && extensions(*next) < extensions(*learned)))
        continue;
      std::size_t covered_before, covered_after;
      std::vector<std::size_t> bad_before, bad_after;
      evaluate(learned->model, covered_before, bad_before);
      evaluate(next->model, covered_after, bad_after);
      if (bad_after.size() > bad_before.size()) continue;
      focus = std::move(merged);
      learned = std::move(next);
    }
    Candidate c{*learned, focus, 0, {}};
    evaluate(c.learned.model, c.covered, c.bad);
    // Separate remaining contradictions with a negated precondition: an atom false at the start
    // of every focus trial and true at the start of a contradicting one.
    while (options.negative_preconditions && !c.bad.empty() && schema.decl.pre.hole) {
      std::optional<std::size_t> chosen;
      std::size_t removed_best = 0;
      for (std::size_t l = 0; l < space.literals.size(); ++l) {
        bool false_in_focus = std::all_of(c.focus.begin(), c.focus.end(),
                                          [&](std::size_t f) { return !trials[f].start[l]; });
        if (!false_in_focus) continue;
        std::size_t removed = static_cast<std::size_t>(std::count_if(
            c.bad.begin(), c.bad.end(), [&](std::size_t b) { return trials[b].start[l]; }));
        if (removed > removed_best) {
          removed_best = removed;
          chosen = l;
        }
      }
      if (!chosen) break;
      Literal negated = space.literals[*chosen];
      negated.negated = true;
      c.learned.model.pre.push_back(negated);
      canonicalize(c.learned.model);
      evaluate(c.learned.model, c.covered, c.bad);
    }
    if (options.trace)
      options.trace("  group " + std::to_string(seed) + ": " +
                    modelText(domain, schema.decl, c.learned.model) + " (from " +
                    std::to_string(c.focus.size()) + " trials, covers " + std::to_string(c.covered) +
                    ", contradicted by " + std::to_string(c.bad.size()) + ")");
    if (!best || better(c, *best)) best = std::move(c);
  }
  if (!best) {
    out.why = options.required_add.empty()
                  ? "no group of trials has a coherent effect"
                  : "no trial made " + literalText(domain, schema.decl, options.required_add[0]) +
                        " true together with a coherent effect";
    return out;
  }
  out.model = best->learned.model;
  out.focus = best->focus;
  // A stale-delete pattern must not match what a focus trial kept true (its `_` would delete it).
  auto kept = [&](const Pattern& p) {
    for (std::size_t f : best->focus) {
      const TrialRecord& r = *trials[f].record;
      const std::vector<model::ObjectIndex>& binding = trials[f].binding;
      const model::TaskSet& set = domain.task_sets.at(r.task_set);
      for (const Atom& a : r.result.end.atoms()) {
        if (!matches(p, a, binding, domain, set)) continue;
        if (options.relevant && !options.relevant(r.task_set, a)) continue;
        bool added = false;
        for (const Literal& l : out.model->add) {
          std::optional<Atom> g = groundLiteral(l, binding, domain, set);
          added = added || (g && *g == a);
        }
        if (!added) return true;
      }
    }
    return false;
  };
  best->learned.unbound_deletes.erase(
      std::remove_if(best->learned.unbound_deletes.begin(), best->learned.unbound_deletes.end(), kept),
      best->learned.unbound_deletes.end());
  out.covered = best->covered;
  out.contradicting = best->bad.size();
  out.unbound_deletes = best->learned.unbound_deletes;
  // An extra parameter: a change on exactly one unbound object, the same in every focus trial.
  // Not one that widens a delete the model has (Holding(_, x) beside Holding(r, x): a put that
  // also frees x from a second holder): that object plays the bound one's part, and a parameter
  // for it would split the action into "with a second holder" and "without". It stays a stale
  // delete.
  // Nor one that stands in for a parameter the policy is given (displacedParameter).
  auto consider = [&](const Pattern& p, bool added) {
    if (!singleWildcard(p) || out.extension || (!added && widensDelete(out.model->del, p))) return;
    if (std::optional<Literal> own = displacedParameter(domain, schema.decl, out.model.value(), p)) {
      if (!out.displaced) out.displaced = own;
      return;
    }
    out.extension = Induction::Extension{p, added};
  };
  for (const Pattern& p : best->learned.unbound_deletes) consider(p, false);
  for (const Pattern& p : best->learned.unbound_adds) consider(p, true);
  return out;
}

}  // namespace btgc::ground
