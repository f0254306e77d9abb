#include "compiler/ground/start_states.h"

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

namespace btgc::ground {

using model::Literal;
using model::ObjectIndex;

bool holdsUnder(const model::Domain& domain, const model::TaskSet& set, const State& state,
                const std::vector<Literal>& literals, const std::vector<ObjectIndex>& binding) {
  for (const Literal& lit : literals) {
    std::optional<Atom> atom = groundLiteral(lit, binding, domain, set);
    bool holds = atom && state.holds(*atom);
    if (holds == lit.negated) return false;
  }
  return true;
}

namespace {

// The schema's literals under a binding in a state, as a key for "tried this situation".
std::vector<bool> situation(const model::Domain& domain, const model::TaskSet& set,
                            const LiteralSpace& space, const State& state,
                            const std::vector<ObjectIndex>& binding) {
  std::vector<bool> key;
  for (const Literal& lit : space.literals) {
    std::optional<Atom> atom = groundLiteral(lit, binding, domain, set);
    key.push_back(atom && state.holds(*atom));
  }
  return key;
}

struct Candidate {
  Start start;
  std::size_t tried = 0;   // earlier trials from the same situation
  std::size_t doubtful = 0;  // literals no set-up managed and no state seen agrees with
  bool reachable = false;  // a state the tasks' plans can pass through (PoolState::reachable)
  // Atoms another action just made true that the binding names: a situation some action
  // created is where this one is likely to do something (Holding(r, src) before a pour).
  std::size_t relevance = 0;
  std::size_t richness = 0;  // literals of the schema that hold: a binding that names the
                             // objects the state relates (x's own support) says more
  std::uint64_t tie = 0;   // random tie-break
};

}  // namespace

std::vector<Start> chooseStarts(const GroundingContext& ctx, const StartQuery& query,
                                std::mt19937_64& rng) {
  const SchemaState& s = ctx.schemas.at(query.schema);
  const model::ActionSchema& decl = s.schema.decl;

  // How often each situation was tried already.
  std::map<std::pair<std::uint32_t, std::vector<bool>>, std::size_t> tried;
  for (std::size_t id : s.trials) {
    const TrialRecord& r = ctx.log[id];
    if (!r.result.realized) continue;
    ++tried[{r.task_set, situation(ctx.domain, ctx.taskSet(r.task_set), s.space, r.result.start,
                                   r.binding)}];
  }

  auto bindingsOf = [&](std::uint32_t t) {
    std::vector<std::vector<ObjectIndex>> out;
    if (query.task_set != model::kNone && query.task_set != t) return out;
    for (std::vector<ObjectIndex>& b : bindings(ctx.domain, ctx.taskSet(t), decl)) {
      bool fits = true;
      for (std::size_t i = 0; i < query.partial.size() && i < b.size(); ++i)
        fits = fits && (query.partial[i] == model::kNone || query.partial[i] == b[i]);
      for (const auto& [param, type] : query.param_types)
        fits = fits && param < b.size() &&
               ctx.domain.isSubtype(ctx.taskSet(t).objects.at(b[param]).type, type);
      if (fits) out.push_back(std::move(b));
    }
    return out;
  };

  std::vector<Candidate> pooled;
  std::map<std::uint32_t, std::vector<std::vector<ObjectIndex>>> all_bindings;
  for (std::uint32_t t = 0; t < ctx.domain.task_sets.size(); ++t) all_bindings[t] = bindingsOf(t);
  std::uniform_int_distribution<std::uint64_t> tie;
  for (const PoolState& p : ctx.pool) {
    const model::TaskSet& set = ctx.taskSet(p.task_set);
    for (const std::vector<ObjectIndex>& b : all_bindings[p.task_set]) {
      if (!holdsUnder(ctx.domain, set, p.state, query.holds, b)) continue;
      Candidate c;
      c.start.task_set = p.task_set;
      c.start.binding = b;
      // Every atom of the vocabulary that holds; the runner makes the other atoms of the
      // declared predicates false, and leaves the rest (reach, say) to the physics.
      for (const Atom& a : p.state.atoms())
        if (a.predicate < ctx.vocabulary.size() && ctx.vocabulary[a.predicate])
          c.start.literals.push_back(toLiteral(a));
      c.start.randomize_others = false;
      c.start.origin = p.origin;
      c.reachable = p.reachable;
      std::vector<bool> key = situation(ctx.domain, set, s.space, p.state, b);
      auto it = tried.find({p.task_set, key});
      c.tried = it == tried.end() ? 0 : it->second;
      c.richness = static_cast<std::size_t>(std::count(key.begin(), key.end(), true));
      for (const Atom& a : p.made_true)
        c.relevance += std::all_of(a.args.begin(), a.args.end(), [&](ObjectIndex o) {
          return std::find(b.begin(), b.end(), o) != b.end();
        });
      c.tie = tie(rng);
      pooled.push_back(std::move(c));
    }
  }
  // One candidate per situation (the least tried first, then the richest).
  const bool created_first = query.created_first;
  std::sort(pooled.begin(), pooled.end(), [created_first](const Candidate& a, const Candidate& b) {
    if (a.tried != b.tried) return a.tried < b.tried;
    if (created_first && (a.relevance > 0) != (b.relevance > 0)) return a.relevance > 0;
    if (a.reachable != b.reachable) return a.reachable;
    if (a.relevance != b.relevance) return a.relevance > b.relevance;
    if (a.richness != b.richness) return a.richness > b.richness;
    return a.tie < b.tie;
  });
  std::vector<Candidate> from_pool;
  std::set<std::pair<std::uint32_t, std::vector<bool>>> taken;
  for (Candidate& c : pooled) {
    const model::TaskSet& set = ctx.taskSet(c.start.task_set);
    State st;
    for (const model::GroundLiteral& l : c.start.literals) st.insert(toAtom(l));
    if (taken.insert({c.start.task_set, situation(ctx.domain, set, s.space, st, c.start.binding)})
            .second)
      from_pool.push_back(std::move(c));
  }

  // A literal a set-up failed to make hold, which no state seen agrees with either.
  std::map<std::tuple<std::uint32_t, Atom, bool>, bool> doubt;
  auto doubtful = [&](std::uint32_t t, const model::GroundLiteral& l) {
    std::tuple<std::uint32_t, Atom, bool> key{t, toAtom(l), l.negated};
    if (!ctx.unrealized.count(key)) return false;
    auto [it, fresh] = doubt.try_emplace(key, true);
    if (fresh)
      for (const PoolState& p : ctx.pool)
        if (p.task_set == t && p.state.holds(std::get<1>(key)) != l.negated) it->second = false;
    return it->second;
  };

  // Random scenarios: the literals under a binding, everything else left to the runner.
  std::vector<Candidate> random;
  for (auto& [t, bs] : all_bindings)
    for (const std::vector<ObjectIndex>& b : bs) {
      Candidate c;
      c.start.task_set = t;
      c.start.binding = b;
      bool ok = true;
      for (const Literal& lit : query.holds) {
        std::optional<Atom> atom = groundLiteral(lit, b, ctx.domain, ctx.taskSet(t));
        if (!atom) {
          ok = ok && lit.negated;
          continue;
        }
        if (!ctx.observable[atom->predicate]) continue;  // the runner cannot arrange it
        model::GroundLiteral g = toLiteral(*atom, lit.negated);
        for (const model::GroundLiteral& other : c.start.literals)
          ok = ok && !(other.predicate == g.predicate && other.args == g.args &&
                       other.negated != g.negated);
        c.start.literals.push_back(std::move(g));
      }
      if (!ok) continue;
      for (const model::GroundLiteral& l : c.start.literals) c.doubtful += doubtful(t, l);
      c.start.randomize_others = true;
      c.start.origin = "random scenario";
      c.tie = tie(rng);
      random.push_back(std::move(c));
    }

  // Greedy picks: objects not yet tried in a parameter first, so that successive trials bind
  // every object (the one out of reach too) before any binding repeats.
  std::vector<std::set<ObjectIndex>> used(decl.params.size());
  for (std::size_t id : s.trials)
    for (std::size_t i = 0; i < ctx.log[id].binding.size() && i < used.size(); ++i)
      used[i].insert(ctx.log[id].binding[i]);
  // Per balanced parameter, how many of the starts chosen so far bind an object of each type.
  std::map<std::uint32_t, std::map<model::TypeId, std::size_t>> picked_types;
  auto typeRepeats = [&](const Candidate& c) {
    std::size_t n = 0;
    const model::TaskSet& set = ctx.taskSet(c.start.task_set);
    for (std::uint32_t i : query.balance_types)
      if (i < c.start.binding.size()) n += picked_types[i][set.objects.at(c.start.binding[i]).type];
    return n;
  };
  auto novelty = [&](const Candidate& c) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < c.start.binding.size() && i < used.size(); ++i)
      n += used[i].count(c.start.binding[i]) == 0;
    return n;
  };
  // Created situations take every other pick from the pool, the first one included: a two-arm
  // lift that never ran through needs the starts where both hands are empty beside the bin,
  // which the tasks' own states are and no other action's trial created.
  std::size_t pool_picks = 0;
  auto take = [&](std::vector<Candidate>& from, std::vector<bool>& done) -> std::optional<Start> {
    const bool want_created = created_first && (&from != &from_pool || pool_picks++ % 2 == 0);
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < from.size(); ++i) {
      if (done[i]) continue;
      if (!best) {
        best = i;
        continue;
      }
      const Candidate &a = from[i], &b = from[*best];
      if (a.tried != b.tried) {
        if (a.tried < b.tried) best = i;
        continue;
      }
      if (a.doubtful != b.doubtful) {
        if (a.doubtful < b.doubtful) best = i;
        continue;
      }
      if (!query.balance_types.empty()) {
        std::size_t ra = typeRepeats(a), rb = typeRepeats(b);
        if (ra != rb) {
          if (ra < rb) best = i;
          continue;
        }
      }
      if (want_created && (a.relevance > 0) != (b.relevance > 0)) {
        if (a.relevance > 0) best = i;
        continue;
      }
      if (a.reachable != b.reachable) {
        if (a.reachable) best = i;
        continue;
      }
      if (a.relevance != b.relevance) {
        if (a.relevance > b.relevance) best = i;
        continue;
      }
      // Among starts some action just created, the binding the state relates most (the held
      // milk as the pour's source, the cup next to it as its target) before new objects.
      if (a.relevance > 0 && a.richness != b.richness) {
        if (a.richness > b.richness) best = i;
        continue;
      }
      std::size_t na = novelty(a), nb = novelty(b);
      if (na != nb) {
        if (na > nb) best = i;
        continue;
      }
      if (a.richness != b.richness) {
        if (a.richness > b.richness) best = i;
        continue;
      }
      if (a.tie < b.tie) best = i;
    }
    if (!best) return std::nullopt;
    done[*best] = true;
    const Start& st = from[*best].start;
    for (std::size_t i = 0; i < st.binding.size() && i < used.size(); ++i) used[i].insert(st.binding[i]);
    const model::TaskSet& set = ctx.taskSet(st.task_set);
    for (std::uint32_t i : query.balance_types)
      if (i < st.binding.size()) ++picked_types[i][set.objects.at(st.binding[i]).type];
    return st;
  };

  std::vector<Start> out;
  std::size_t want_random = static_cast<std::size_t>(query.random_fraction * query.count + 0.5);
  if (from_pool.empty()) want_random = query.count;
  std::vector<bool> pool_done(from_pool.size(), false), random_done(random.size(), false);
  std::size_t taken_random = 0;
  while (out.size() < query.count) {
    bool prefer_random = taken_random < want_random;
    std::optional<Start> next = prefer_random ? take(random, random_done) : take(from_pool, pool_done);
    if (next) {
      taken_random += prefer_random;
    } else {
      next = prefer_random ? take(from_pool, pool_done) : take(random, random_done);
      if (next) taken_random += !prefer_random;
    }
    if (!next) break;
    out.push_back(std::move(*next));
  }
  // Few situations: repeat them (a repeat is still a new physical trial).
  for (std::size_t k = 0; !out.empty() && out.size() < query.count; ++k) out.push_back(out[k]);
  return out;
}

}  // namespace btgc::ground
