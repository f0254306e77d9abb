#include "compiler/plan/ground.h"

#include <algorithm>
#include <optional>
#include <unordered_map>
#include <unordered_set>

namespace btgc::plan {

namespace {

using model::ObjectIndex;
using model::kNone;

// A ground atom as a key: {predicate, arg0, arg1, ...}.
using AtomKey = std::vector<std::uint32_t>;
struct AtomKeyHash {
  std::size_t operator()(const AtomKey& key) const noexcept {
    std::size_t h = 0xcbf29ce484222325ull;
    for (std::uint32_t v : key) h = (h ^ v) * 0x100000001b3ull;
    return h;
  }
};

using RawAtom = std::uint32_t;               // index into AtomTable
inline constexpr RawAtom kMissingAtom = kNone;  // names an object the task set does not have

class AtomTable {
 public:
  RawAtom intern(const AtomKey& key) {
    auto [it, inserted] = index_.emplace(key, static_cast<RawAtom>(keys_.size()));
    if (inserted) keys_.push_back(key);
    return it->second;
  }
  RawAtom find(const AtomKey& key) const {
    auto it = index_.find(key);
    return it == index_.end() ? kMissingAtom : it->second;
  }
  const AtomKey& key(RawAtom atom) const { return keys_[atom]; }
  std::size_t size() const { return keys_.size(); }

 private:
  std::vector<AtomKey> keys_;
  std::unordered_map<AtomKey, RawAtom, AtomKeyHash> index_;
};

model::GroundLiteral toLiteral(const AtomKey& key, bool negated) {
  model::GroundLiteral lit;
  lit.predicate = key[0];
  lit.args.assign(key.begin() + 1, key.end());
  lit.negated = negated;
  return lit;
}

// A binding of a schema before static atoms are known: raw atoms, not facts yet.
struct RawAction {
  model::ActionId schema = kNone;
  std::vector<ObjectIndex> args;
  std::vector<RawAtom> pre_pos, pre_neg, add, del;
  std::vector<model::GroundLiteral> missing_pre;  // positive preconditions naming unknown objects
};

class Grounder {
 public:
  Grounder(const model::Domain& domain, const model::TaskSet& set) : d_(domain), set_(set) {}

  GroundingResult run(const std::vector<std::uint32_t>& tasks);

 private:
  void classifyPredicates();
  void groundSchema(model::ActionId id);
  void enumerate(const model::ActionSchema& schema, std::size_t param,
                 std::vector<ObjectIndex>& binding);
  void emitBinding(const model::ActionSchema& schema, const std::vector<ObjectIndex>& binding);
  ObjectIndex resolve(const model::Term& term, const std::vector<ObjectIndex>& binding) const;
  // Whether a static-relation literal holds under a (partial) binding.
  bool staticHolds(const model::Literal& lit, const std::vector<ObjectIndex>& binding) const;
  void expandWildcardDelete(const model::Literal& lit, const std::vector<ObjectIndex>& binding,
                            std::vector<RawAtom>& out);
  void finish(GroundingResult& result, const std::vector<std::uint32_t>& tasks);

  const model::Domain& d_;
  const model::TaskSet& set_;
  AtomTable atoms_;
  std::unordered_set<RawAtom> init_;
  std::vector<bool> fluent_predicate_;
  std::vector<bool> static_relation_;  // static, with initial facts: filters bindings
  std::vector<RawAction> raw_;
  // Wildcard deletes are expanded once every add is known (only atoms that can be true matter).
  struct PendingWildcard {
    std::size_t raw_action;
    const model::Literal* literal;
  };
  std::vector<PendingWildcard> wildcards_;
  // Per schema being grounded: the static-relation preconditions checked after each parameter.
  std::vector<std::vector<const model::Literal*>> checks_after_param_;
};

void Grounder::classifyPredicates() {
  const std::size_t n = d_.predicates.size();
  fluent_predicate_.assign(n, false);
  static_relation_.assign(n, false);
  for (const model::ActionSchema& a : d_.actions) {
    if (a.pre.hole || a.add.hole || a.del.hole) continue;
    for (const model::Literal& lit : a.add.literals)
      if (lit.predicate < n) fluent_predicate_[lit.predicate] = true;
    for (const model::Literal& lit : a.del.literals)
      if (lit.predicate < n) fluent_predicate_[lit.predicate] = true;
  }
  // A static predicate without any initial fact is a modelling gap (nothing makes it true), not
  // a relation: it is grounded like a fluent one so the dropped actions can explain the gap.
  for (const model::GroundLiteral& lit : set_.init)
    if (lit.predicate < n && !lit.negated && !fluent_predicate_[lit.predicate])
      static_relation_[lit.predicate] = true;
}

ObjectIndex Grounder::resolve(const model::Term& term,
                              const std::vector<ObjectIndex>& binding) const {
  switch (term.kind) {
    case model::Term::Kind::Param:
      return term.param < binding.size() ? binding[term.param] : kNone;
    case model::Term::Kind::Constant: {
      auto found = set_.findObject(term.constant);
      return found ? *found : kNone;
    }
    case model::Term::Kind::Wildcard:
      return kNone;
  }
  return kNone;
}

bool Grounder::staticHolds(const model::Literal& lit,
                           const std::vector<ObjectIndex>& binding) const {
  AtomKey key{lit.predicate};
  bool missing = false;
  for (const model::Term& t : lit.args) {
    ObjectIndex o = resolve(t, binding);
    if (o == kNone) missing = true;
    key.push_back(o);
  }
  bool present = !missing && init_.count(atoms_.find(key)) > 0;
  return present != lit.negated;
}

void Grounder::groundSchema(model::ActionId id) {
  const model::ActionSchema& schema = d_.actions[id];
  // Each static-relation precondition is checked as soon as its last parameter is bound.
  checks_after_param_.assign(schema.params.size() + 1, {});
  for (const model::Literal& lit : schema.pre.literals) {
    if (lit.predicate >= static_relation_.size() || !static_relation_[lit.predicate]) continue;
    std::size_t last = 0;  // 0: no parameter (constants only); i + 1: after parameter i
    for (const model::Term& t : lit.args)
      if (t.kind == model::Term::Kind::Param) last = std::max<std::size_t>(last, t.param + 1);
    checks_after_param_[std::min(last, schema.params.size())].push_back(&lit);
  }
  std::vector<ObjectIndex> binding;
  for (const model::Literal* lit : checks_after_param_[0])
    if (!staticHolds(*lit, binding)) return;
  enumerate(schema, 0, binding);
}

void Grounder::enumerate(const model::ActionSchema& schema, std::size_t param,
                         std::vector<ObjectIndex>& binding) {
  if (param == schema.params.size()) {
    emitBinding(schema, binding);
    return;
  }
  const model::Parameter& p = schema.params[param];
  if (!p.type.is_object) return;  // action parameters are object-typed; the checker says so
  for (ObjectIndex o : d_.objectsOfType(set_, p.type.object_type)) {
    // Distinct parameters name distinct objects (Stack(r, x, s) never stacks x on itself).
    if (std::find(binding.begin(), binding.end(), o) != binding.end()) continue;
    binding.push_back(o);
    bool ok = true;
    for (const model::Literal* lit : checks_after_param_[param + 1])
      if (!staticHolds(*lit, binding)) {
        ok = false;
        break;
      }
    if (ok) enumerate(schema, param + 1, binding);
    binding.pop_back();
  }
}

void Grounder::emitBinding(const model::ActionSchema& schema,
                           const std::vector<ObjectIndex>& binding) {
  RawAction raw;
  raw.schema = static_cast<model::ActionId>(&schema - d_.actions.data());
  raw.args = binding;
  auto atomOf = [&](const model::Literal& lit, bool& missing) {
    AtomKey key{lit.predicate};
    missing = false;
    for (const model::Term& t : lit.args) {
      ObjectIndex o = resolve(t, binding);
      if (o == kNone) missing = true;
      key.push_back(o);
    }
    return missing ? kMissingAtom : atoms_.intern(key);
  };
  for (const model::Literal& lit : schema.pre.literals) {
    if (lit.predicate < static_relation_.size() && static_relation_[lit.predicate]) continue;
    bool missing;
    RawAtom atom = atomOf(lit, missing);
    if (missing) {
      if (!lit.negated) {
        model::GroundLiteral missing_lit{lit.predicate, {}, false, {}};
        for (const model::Term& t : lit.args) missing_lit.args.push_back(resolve(t, binding));
        raw.missing_pre.push_back(std::move(missing_lit));
      }
      continue;  // an atom over an unknown object is false: "not" of it holds
    }
    (lit.negated ? raw.pre_neg : raw.pre_pos).push_back(atom);
  }
  for (const model::Literal& lit : schema.add.literals) {
    bool missing;
    RawAtom atom = atomOf(lit, missing);
    if (!missing) raw.add.push_back(atom);
  }
  for (const model::Literal& lit : schema.del.literals) {
    bool wildcard = false;
    for (const model::Term& t : lit.args) wildcard |= t.kind == model::Term::Kind::Wildcard;
    if (wildcard) {
      wildcards_.push_back({raw_.size(), &lit});
      continue;
    }
    bool missing;
    RawAtom atom = atomOf(lit, missing);
    if (!missing) raw.del.push_back(atom);
  }
  raw_.push_back(std::move(raw));
}

void Grounder::expandWildcardDelete(const model::Literal& lit,
                                    const std::vector<ObjectIndex>& binding,
                                    std::vector<RawAtom>& out) {
  const model::Predicate& pred = d_.predicates[lit.predicate];
  // Odometer over the wildcard positions; other positions are fixed by the binding.
  std::vector<std::vector<ObjectIndex>> choices;
  for (std::size_t i = 0; i < lit.args.size(); ++i) {
    if (lit.args[i].kind == model::Term::Kind::Wildcard) {
      model::TypeId type = i < pred.params.size() ? pred.params[i].type.object_type : 0;
      choices.push_back(d_.objectsOfType(set_, type));
    } else {
      ObjectIndex o = resolve(lit.args[i], binding);
      if (o == kNone) return;
      choices.push_back({o});
    }
    if (choices.back().empty()) return;
  }
  std::vector<std::size_t> at(choices.size(), 0);
  while (true) {
    AtomKey key{lit.predicate};
    for (std::size_t i = 0; i < choices.size(); ++i) key.push_back(choices[i][at[i]]);
    RawAtom atom = atoms_.find(key);  // atoms never mentioned are never true
    if (atom != kMissingAtom) out.push_back(atom);
    std::size_t i = 0;
    while (i < at.size() && ++at[i] == choices[i].size()) at[i++] = 0;
    if (i == at.size()) break;
  }
}

void sortUnique(std::vector<FactId>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

void Grounder::finish(GroundingResult& result, const std::vector<std::uint32_t>& tasks) {
  for (const PendingWildcard& w : wildcards_)
    expandWildcardDelete(*w.literal, raw_[w.raw_action].args, raw_[w.raw_action].del);

  // An atom is fluent iff some binding adds it or (really) deletes it.
  std::vector<bool> added(atoms_.size(), false), changed(atoms_.size(), false);
  for (RawAction& raw : raw_) {
    std::sort(raw.add.begin(), raw.add.end());
    raw.add.erase(std::unique(raw.add.begin(), raw.add.end()), raw.add.end());
    std::vector<RawAtom> del;
    for (RawAtom a : raw.del)
      if (!std::binary_search(raw.add.begin(), raw.add.end(), a)) del.push_back(a);
    raw.del = std::move(del);
    for (RawAtom a : raw.add) added[a] = changed[a] = true;
    for (RawAtom a : raw.del) changed[a] = true;
  }
  auto isInit = [&](RawAtom a) { return init_.count(a) > 0; };

  SymbolicTask& task = result.task;
  std::vector<FactId> fact_of(atoms_.size(), kNone);
  auto factOf = [&](RawAtom a) {
    if (fact_of[a] == kNone) {
      fact_of[a] = static_cast<FactId>(task.facts.size());
      const AtomKey& key = atoms_.key(a);
      task.facts.push_back(Fact{key[0], {key.begin() + 1, key.end()}, false, kNone});
    }
    return fact_of[a];
  };
  // Negative literals refer to complements, which exist only once every atom has its fact:
  // they are collected as atoms here and resolved at the end.
  std::vector<FactId> negative_atoms;
  std::vector<std::vector<FactId>> negative_pre;  // per kept action

  for (RawAction& raw : raw_) {
    std::optional<model::GroundLiteral> blocking;
    if (!raw.missing_pre.empty()) blocking = raw.missing_pre.front();
    for (RawAtom a : raw.pre_pos)
      if (!blocking && !changed[a] && !isInit(a)) blocking = toLiteral(atoms_.key(a), false);
    for (RawAtom a : raw.pre_neg)
      if (!blocking && !changed[a] && isInit(a)) blocking = toLiteral(atoms_.key(a), true);
    if (blocking) {
      DroppedAction dropped{raw.schema, raw.args, *blocking, {}};
      for (RawAtom a : raw.add) dropped.adds.push_back(toLiteral(atoms_.key(a), false));
      result.dropped.push_back(std::move(dropped));
      continue;
    }
    GroundAction action;
    action.schema = raw.schema;
    action.args = raw.args;
    action.cost = d_.actions[raw.schema].cost;
    std::vector<FactId> negative;
    for (RawAtom a : raw.pre_pos)
      if (changed[a]) action.pre.push_back(factOf(a));
    for (RawAtom a : raw.pre_neg)
      if (changed[a]) negative.push_back(factOf(a));
    for (RawAtom a : raw.add) action.add.push_back(factOf(a));
    for (RawAtom a : raw.del) action.del.push_back(factOf(a));
    sortUnique(action.pre);
    sortUnique(action.add);
    sortUnique(action.del);
    negative_atoms.insert(negative_atoms.end(), negative.begin(), negative.end());
    negative_pre.push_back(std::move(negative));
    task.actions.push_back(std::move(action));
  }

  std::vector<std::vector<FactId>> negative_goal;
  for (std::uint32_t t : tasks) {
    Goal goal;
    goal.task = t;
    std::vector<FactId> negative;
    for (const model::GroundLiteral& lit : set_.tasks[t].goal) {
      AtomKey key{lit.predicate};
      key.insert(key.end(), lit.args.begin(), lit.args.end());
      RawAtom a = atoms_.find(key);
      if (a == kMissingAtom || !changed[a]) {  // static: decided by the initial state
        bool holds = (a != kMissingAtom && isInit(a)) != lit.negated;
        if (!holds) goal.impossible.push_back(lit);
        continue;
      }
      (lit.negated ? negative : goal.facts).push_back(factOf(a));
    }
    negative_atoms.insert(negative_atoms.end(), negative.begin(), negative.end());
    negative_goal.push_back(std::move(negative));
    task.goals.push_back(std::move(goal));
  }

  // Initial state: the fluent atoms that hold and that anything refers to.
  for (RawAtom a : init_)
    if (changed[a] && fact_of[a] != kNone) task.init.push_back(fact_of[a]);
  sortUnique(task.init);
  for (std::size_t a = 0; a < atoms_.size(); ++a)
    if (!changed[a]) ++result.static_atoms;

  sortUnique(negative_atoms);
  addComplements(task, negative_atoms);
  for (std::size_t i = 0; i < task.actions.size(); ++i) {
    GroundAction& action = task.actions[i];
    for (FactId f : negative_pre[i]) action.pre.push_back(task.facts[f].complement);
    sortUnique(action.pre);
  }
  for (std::size_t i = 0; i < task.goals.size(); ++i) {
    for (FactId f : negative_goal[i]) task.goals[i].facts.push_back(task.facts[f].complement);
    sortUnique(task.goals[i].facts);
  }
}

GroundingResult Grounder::run(const std::vector<std::uint32_t>& tasks) {
  GroundingResult result;
  classifyPredicates();
  for (const model::GroundLiteral& lit : set_.init) {
    if (lit.negated) continue;  // closed world: an initial "not" states the default
    AtomKey key{lit.predicate};
    key.insert(key.end(), lit.args.begin(), lit.args.end());
    init_.insert(atoms_.intern(key));
  }
  for (model::ActionId id = 0; id < d_.actions.size(); ++id) {
    const model::ActionSchema& a = d_.actions[id];
    if (a.pre.hole || a.add.hole || a.del.hole) {
      result.actions_with_holes.push_back(id);
      continue;
    }
    groundSchema(id);
  }
  finish(result, tasks);
  return result;
}

}  // namespace

GroundingResult Ground(const model::Domain& domain, std::uint32_t task_set,
                       const std::vector<std::uint32_t>& tasks) {
  const model::TaskSet& set = domain.task_sets.at(task_set);
  std::vector<std::uint32_t> selected = tasks;
  if (selected.empty())
    for (std::uint32_t t = 0; t < set.tasks.size(); ++t) selected.push_back(t);
  Grounder grounder(domain, set);
  return grounder.run(selected);
}

}  // namespace btgc::plan
