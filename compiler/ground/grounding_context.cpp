#include "compiler/ground/grounding_context.h"

#include <algorithm>
#include <ostream>

#include "compiler/ground/trial_pool.h"

namespace btgc::ground {

using model::Literal;
using model::ObjectIndex;
using model::Term;

namespace {

void mark(std::vector<bool>& used, const std::vector<Literal>& literals) {
  for (const Literal& l : literals)
    if (l.predicate < used.size()) used[l.predicate] = true;
}

// The kind of object a written `_` stands for: the type of the parameter another literal of the
// action has in its place (`del: InReach(r, _)` beside `add: InReach(r, s)` with s: fixture is
// about fixtures), else the predicate's. Read as any surface, the drive's delete took in the
// reach of the object in the hand, which travels with the base, and the refiner added
// HandEmpty(r) to MoveTo (Tidy Home with defects, Simbody).
model::TypeId wildcardKind(const model::Domain& domain, const model::ActionSchema& action,
                           const Literal& literal, std::size_t position) {
  for (const model::LiteralSet* clause : {&action.pre, &action.add, &action.del})
    for (const Literal& other : clause->literals) {
      if (other.predicate != literal.predicate || position >= other.args.size()) continue;
      const Term& t = other.args[position];
      if (t.kind == Term::Kind::Param) return action.params[t.param].type.object_type;
    }
  return domain.predicates[literal.predicate].params[position].type.object_type;
}

}  // namespace

GroundingContext::GroundingContext(const model::Domain& input_domain, TrialRunner& trial_runner,
                                   const GroundOptions& ground_options, ProgressSink* progress)
    : input(input_domain),
      domain(input_domain),
      runner(trial_runner),
      options(ground_options),
      progress_sink(progress),
      sampler(input_domain, SamplerOptions{ground_options.use_execution_contexts}),
      rng(ground_options.seed),
      start_(std::chrono::steady_clock::now()) {
  const std::size_t n = domain.predicates.size();
  observable.assign(n, false);
  for (model::PredicateId p = 0; p < n; ++p) observable[p] = runner.senses(p);
  // The vocabulary starts with what the task sets and the written models talk about; a
  // predicate the author never mentions joins it once a trial changes one of its atoms.
  std::vector<bool> used(n, false);
  for (const model::TaskSet& set : domain.task_sets) {
    for (const model::GroundLiteral& l : set.init) used[l.predicate] = true;
    for (const model::Task& t : set.tasks)
      for (const model::GroundLiteral& l : t.goal) used[l.predicate] = true;
  }
  for (const model::ActionSchema& a : domain.actions) {
    mark(used, a.pre.literals);
    mark(used, a.add.literals);
    mark(used, a.del.literals);
  }
  vocabulary.assign(n, false);
  for (model::PredicateId p = 0; p < n; ++p) vocabulary[p] = observable[p] && used[p];
  declared = vocabulary;
  sensed_init.assign(domain.task_sets.size(), {});
  for (const model::TaskSet& set : domain.task_sets) {
    std::set<std::vector<model::TypeId>> kinds;
    auto add = [&](const model::GroundLiteral& l) {
      std::vector<model::TypeId> k{l.predicate};
      for (ObjectIndex o : l.args) k.push_back(set.objects.at(o).type);
      kinds.insert(std::move(k));
    };
    for (const model::GroundLiteral& l : set.init) add(l);
    for (const model::Task& t : set.tasks)
      for (const model::GroundLiteral& l : t.goal) add(l);
    ground_kinds_.push_back(std::move(kinds));
  }
  for (const model::ActionSchema& a : domain.actions)
    for (const model::LiteralSet* clause : {&a.pre, &a.add, &a.del})
      for (const Literal& l : clause->literals) {
        std::vector<model::TypeId> k{l.predicate};
        for (std::size_t i = 0; i < l.args.size(); ++i) {
          const model::Term& t = l.args[i];
          k.push_back(t.kind == Term::Kind::Param ? a.params[t.param].type.object_type
                                                  : wildcardKind(domain, a, l, i));
        }
        written_kinds_.push_back(std::move(k));
      }

  for (Schema& s : schemasOf(domain)) {
    SchemaState state;
    state.schema = std::move(s);
    schemas.push_back(std::move(state));
  }
  per_schema_counter_.assign(schemas.size(), 0);
  for (std::uint32_t i = 0; i < schemas.size(); ++i) refresh(i);
  for (std::uint32_t t = 0; t < domain.task_sets.size(); ++t)
    addPool(t, initialState(domain.task_sets[t]), "init", false, {}, true);
}

bool GroundingContext::relevant(std::uint32_t task_set, const Atom& atom) const {
  if (atom.predicate >= vocabulary.size() || !vocabulary[atom.predicate]) return false;
  if (!declared[atom.predicate]) return true;
  const model::TaskSet& set = domain.task_sets.at(task_set);
  std::vector<model::TypeId> kind{atom.predicate};
  for (ObjectIndex o : atom.args) kind.push_back(set.objects.at(o).type);
  if (ground_kinds_.at(task_set).count(kind)) return true;
  // A kind of a subtype fits: InReach over a cabinet (a container, a fixture) when the author
  // says which table (a fixture) the robot reaches.
  for (const std::vector<model::TypeId>& k : ground_kinds_.at(task_set)) {
    if (k[0] != atom.predicate || k.size() != kind.size()) continue;
    bool fits = true;
    for (std::size_t i = 1; i < k.size() && fits; ++i) fits = domain.isSubtype(kind[i], k[i]);
    if (fits) return true;
  }
  for (const std::vector<model::TypeId>& k : written_kinds_) {
    if (k[0] != atom.predicate || k.size() != kind.size()) continue;
    bool fits = true;
    for (std::size_t i = 1; i < k.size() && fits; ++i) fits = domain.isSubtype(kind[i], k[i]);
    if (fits) return true;
  }
  return false;
}

State GroundingContext::relevantPart(std::uint32_t task_set, const State& state) const {
  std::vector<Atom> atoms;
  for (const Atom& a : state.atoms())
    if (relevant(task_set, a)) atoms.push_back(a);
  return State(std::move(atoms));
}

bool GroundingContext::admissible(const model::ActionSchema& schema, const Literal& lit) const {
  if (!declared[lit.predicate]) return true;
  const model::Predicate& pred = domain.predicates[lit.predicate];
  auto typeAt = [&](std::size_t i) {
    const model::Term& t = lit.args[i];
    return t.kind == Term::Kind::Param ? schema.params[t.param].type.object_type
                                       : pred.params[i].type.object_type;
  };
  // Related types: one is a subtype of the other (a `surface` parameter can be a table).
  auto related = [&](model::TypeId a, model::TypeId b) {
    return domain.isSubtype(a, b) || domain.isSubtype(b, a);
  };
  for (const auto& kinds : ground_kinds_)
    for (const std::vector<model::TypeId>& k : kinds) {
      if (k[0] != lit.predicate || k.size() != lit.args.size() + 1) continue;
      bool fits = true;
      for (std::size_t i = 0; i < lit.args.size() && fits; ++i)
        fits = lit.args[i].kind == Term::Kind::Wildcard || related(typeAt(i), k[i + 1]);
      if (fits) return true;
    }
  for (const std::vector<model::TypeId>& k : written_kinds_) {
    if (k[0] != lit.predicate || k.size() != lit.args.size() + 1) continue;
    bool fits = true;
    for (std::size_t i = 0; i < lit.args.size() && fits; ++i)
      fits = lit.args[i].kind == Term::Kind::Wildcard || related(typeAt(i), k[i + 1]);
    if (fits) return true;
  }
  return false;
}

void GroundingContext::refresh(std::uint32_t schema) {
  const model::ActionSchema& decl = schemas[schema].schema.decl;
  schemas[schema].space = literalSpace(domain, decl, vocabulary,
                                       [&](const Literal& l) { return admissible(decl, l); });
}

std::string GroundingContext::text(std::uint32_t schema, const ActionModel& model) const {
  return modelText(domain, schemas[schema].schema.decl, model);
}

bool GroundingContext::addPool(std::uint32_t task_set, const State& state, std::string origin,
                               bool sensed, std::vector<Atom> made_true, bool reachable) {
  for (PoolState& p : pool)
    if (p.task_set == task_set && p.state == state) {
      if (reachable && !p.reachable) {
        p.reachable = true;
        p.origin += " (" + origin + ")";
        p.made_true = std::move(made_true);
      }
      return false;
    }
  pool.push_back(
      PoolState{task_set, state, std::move(origin), sensed, std::move(made_true), reachable});
  return true;
}

void GroundingContext::noteVocabulary(const TrialRecord& record) {
  const TrialResult& r = record.result;
  bool changed = false;
  auto note = [&](const Atom& a) {
    if (a.predicate < vocabulary.size() && observable[a.predicate] && !vocabulary[a.predicate]) {
      vocabulary[a.predicate] = true;
      changed = true;
    }
  };
  for (const Atom& a : r.start.atoms())
    if (!r.end.holds(a)) note(a);
  for (const Atom& a : r.end.atoms())
    if (!r.start.holds(a)) note(a);
  if (changed)
    for (std::uint32_t i = 0; i < schemas.size(); ++i) refresh(i);
}

std::vector<std::size_t> GroundingContext::run(const std::vector<TrialPlan>& plans) {
  std::vector<TrialRequest> requests;
  std::vector<model::PredicateId> closed;
  for (model::PredicateId p = 0; p < declared.size(); ++p)
    if (declared[p]) closed.push_back(p);
  for (const TrialPlan& plan : plans) {
    const SchemaState& s = schemas.at(plan.schema);
    const model::TaskSet& set = taskSet(plan.task_set);
    TrialRequest r;
    r.task_set = plan.task_set;
    r.action = bindingText(domain, set, s.schema.decl, plan.binding);
    if (s.candidate) r.model = text(plan.schema, *s.candidate);
    r.policy = plan.policy;
    if (plan.policy != model::kNone)
      r.objects = policyObjects(domain, s.schema.decl, plan.policy, plan.binding).value_or(
          std::vector<ObjectIndex>{});
    r.hyperparameters = plan.hyperparameters;
    r.start = plan.start;
    r.randomize_others = plan.randomize_others;
    r.closed = closed;
    r.seed = trialSeed(options.seed, hashText(s.schema.name(domain)),
                       per_schema_counter_[plan.schema]++);
    requests.push_back(std::move(r));
  }
  std::atomic<bool> never{false};
  TrialPoolOptions pool_options{options.jobs, options.stop ? options.stop : &never};
  if (options.budget_seconds > 0)
    pool_options.deadline =
        start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                     std::chrono::duration<double>(options.budget_seconds));
  std::vector<TrialResult> results = runTrials(runner, requests, pool_options);

  std::vector<std::size_t> ids;
  for (std::size_t i = 0; i < plans.size(); ++i) {
    TrialRecord rec;
    rec.id = log.size();
    rec.schema = plans[i].schema;
    rec.task_set = plans[i].task_set;
    rec.binding = plans[i].binding;
    rec.policy = plans[i].policy;
    rec.hyperparameters = plans[i].hyperparameters;
    rec.purpose = plans[i].purpose;
    rec.seed = requests[i].seed;
    rec.result = std::move(results[i]);
    log.push_back(std::move(rec));
    const TrialRecord& stored = log.back();
    schemas[stored.schema].trials.push_back(stored.id);
    ids.push_back(stored.id);
    const bool skipped = std::find(stored.result.problems.begin(), stored.result.problems.end(),
                                   std::string(kInterrupted)) != stored.result.problems.end();
    if (!stored.result.realized && !skipped)  // a skipped trial says nothing of its start
      for (const model::GroundLiteral& l : requests[i].start)
        unrealized.insert({stored.task_set, toAtom(l), l.negated});
    if (stored.result.realized) {
      noteVocabulary(stored);
      addPool(stored.task_set, stored.result.start, "start of trial " + std::to_string(stored.id),
              true);
      std::vector<Atom> made_true;
      for (const Atom& a : stored.result.end.atoms())
        if (!stored.result.start.holds(a) && vocabulary[a.predicate]) made_true.push_back(a);
      addPool(stored.task_set, stored.result.end, "end of trial " + std::to_string(stored.id),
              true, std::move(made_true));
    }
  }
  report("sample", plans.empty() ? "" : plans.front().purpose);
  return ids;
}

std::vector<ObjectIndex> GroundingContext::relatedBinding(std::uint32_t schema,
                                                          const TrialRecord& r) const {
  const SchemaState& s = schemas.at(schema);
  const model::ActionSchema& decl = s.schema.decl;
  std::vector<ObjectIndex> binding = r.binding;
  std::optional<std::vector<std::uint32_t>> given =
      domain.policyArguments(decl, domain.policies.at(r.policy));
  if (!given) return binding;
  const model::TaskSet& set = taskSet(r.task_set);
  for (std::uint32_t p = 0; p < binding.size() && p < decl.params.size(); ++p) {
    if (std::find(given->begin(), given->end(), p) != given->end()) continue;
    if (!decl.params[p].type.is_object) continue;
    // How strongly the start relates the object bound to p to the others: a true literal that
    // joins p to another parameter counts 2, one over p alone 1.
    auto relatedness = [&](const std::vector<ObjectIndex>& b) {
      std::size_t score = 0;
      for (const Literal& lit : s.space.literals) {
        bool mentions = false, joins = false;
        for (const model::Term& t : lit.args)
          if (t.kind == model::Term::Kind::Param) (t.param == p ? mentions : joins) = true;
        if (!mentions) continue;
        std::optional<Atom> atom = groundLiteral(lit, b, domain, set);
        if (atom && r.result.start.holds(*atom)) score += joins ? 2 : 1;
      }
      return score;
    };
    std::size_t best = relatedness(binding);
    std::vector<ObjectIndex> candidate = binding;
    for (ObjectIndex o = 0; o < set.objects.size(); ++o) {
      if (std::find(binding.begin(), binding.end(), o) != binding.end()) continue;
      if (!domain.isSubtype(set.objects[o].type, decl.params[p].type.object_type)) continue;
      candidate[p] = o;
      std::size_t score = relatedness(candidate);
      if (score > best) {
        best = score;
        binding[p] = o;
      }
    }
  }
  return binding;
}

std::vector<LiftedTrial> GroundingContext::lifted(std::uint32_t schema,
                                                  model::PolicyId policy) const {
  const SchemaState& s = schemas.at(schema);
  std::vector<LiftedTrial> out;
  for (std::size_t id : s.trials) {
    const TrialRecord& r = log[id];
    if (policy != model::kNone && r.policy != policy) continue;
    if (!r.result.realized || r.policy == model::kNone) continue;
    out.push_back(lift(domain, s.schema.decl, s.space, r, relevance(), relatedBinding(schema, r)));
  }
  return out;
}

bool GroundingContext::propose(std::uint32_t schema, const ActionModel& model,
                               const std::string& why) {
  SchemaState& s = schemas.at(schema);
  std::string t = text(schema, model);
  if (std::find(s.rejected.begin(), s.rejected.end(), t) != s.rejected.end()) return false;
  if ((s.candidate && *s.candidate == model) || (s.verified && s.verified->model == model))
    return false;
  if (std::find(s.proposed.begin(), s.proposed.end(), t) == s.proposed.end()) {
    s.proposed.push_back(t);
    ++candidates_proposed;
  }
  s.candidate = model;
  trace("propose " + s.schema.name(domain) + ": " + t + (why.empty() ? "" : "  [" + why + "]"));
  report("propose", s.schema.name(domain) + " " + t + (why.empty() ? "" : " (" + why + ")"));
  return true;
}

std::uint32_t GroundingContext::addSchema(Schema schema) {
  SchemaState state;
  state.schema = std::move(schema);
  schemas.push_back(std::move(state));
  per_schema_counter_.push_back(0);
  const auto index = static_cast<std::uint32_t>(schemas.size() - 1);
  refresh(index);
  return index;
}

void GroundingContext::extend(std::uint32_t schema, const Pattern& pattern, bool added) {
  SchemaState& s = schemas.at(schema);
  std::size_t position = 0;
  for (std::size_t i = 0; i < pattern.args.size(); ++i)
    if (pattern.args[i].kind == Term::Kind::Wildcard) position = i;
  const model::Predicate& pred = domain.predicates.at(pattern.predicate);
  model::Parameter param = pred.params.at(position);
  std::string name = domain.nameOf(param.name);
  auto taken = [&](const std::string& n) {
    return std::any_of(s.schema.decl.params.begin(), s.schema.decl.params.end(),
                       [&](const model::Parameter& p) { return domain.nameOf(p.name) == n; });
  };
  for (int k = 2; taken(name); ++k) name = domain.nameOf(param.name) + std::to_string(k);
  param.name = domain.symbols.intern(name);
  param.span = {};
  s.schema.decl.params.push_back(param);
  ++s.schema.extensions;
  const auto index = static_cast<std::uint32_t>(s.schema.decl.params.size() - 1);
  // The new parameter is the object the pattern's change was about in each trial.
  for (std::size_t id : s.trials) {
    TrialRecord& r = log[id];
    const model::TaskSet& set = taskSet(r.task_set);
    ObjectIndex chosen = model::kNone;
    auto consider = [&](const State& where, const State& other, bool need_change) {
      for (const Atom& a : where.atoms()) {
        if (chosen != model::kNone) return;
        if (!matches(pattern, a, r.binding, domain, set)) continue;
        if (need_change && other.holds(a)) continue;
        ObjectIndex o = a.args[position];
        if (std::find(r.binding.begin(), r.binding.end(), o) == r.binding.end()) chosen = o;
      }
    };
    const State& before = r.result.start;
    const State& after = r.result.end;
    if (added) {
      consider(after, before, true);
      consider(after, before, false);
    } else {
      consider(before, after, true);
      consider(before, after, false);
    }
    r.binding.push_back(chosen);
  }
  refresh(schema);
  Refinement note{s.schema.name(domain), "added parameter",
                  name + ": " + domain.nameOf(domain.types[param.type.object_type].name),
                  "every trial that changed anything also " +
                      std::string(added ? "made true " : "made false ") +
                      literalText(domain, s.schema.decl, pattern) +
                      " for an object the policy is not given",
                  cycle};
  refinements.push_back(note);
  (void)index;
}

void GroundingContext::trace(const std::string& line) const {
  if (trace_sink) *trace_sink << line << "\n";
}

bool GroundingContext::stopRequested() const { return !stopReason().empty(); }

std::string GroundingContext::stopReason() const {
  if (options.stop && options.stop->load()) return "interrupt";
  if (options.budget_seconds > 0 && elapsed() > options.budget_seconds) return "budget";
  return "";
}

double GroundingContext::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void GroundingContext::report(const std::string& phase, const std::string& detail) {
  if (!progress_sink) return;
  Progress p;
  p.phase = phase;
  p.detail = detail;
  p.cycle = cycle;
  p.candidates = candidates_proposed;
  p.verified = candidates_verified;
  p.trials = log.size();
  p.consistent = consistent_trials;
  p.seconds = elapsed();
  progress_sink->onProgress(p);
}

}  // namespace btgc::ground
