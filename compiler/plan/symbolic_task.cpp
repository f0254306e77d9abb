#include "compiler/plan/symbolic_task.h"

#include <algorithm>

namespace btgc::plan {

namespace {

std::string argsText(const std::vector<model::ObjectIndex>& args, const model::Domain* domain,
                     const model::TaskSet* set) {
  std::string out = "(";
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (i) out += ", ";
    if (domain && set && args[i] < set->objects.size())
      out += domain->nameOf(set->objects[args[i]].name);
    else
      out += std::to_string(args[i]);
  }
  return out + ")";
}

bool sortedUnique(const std::vector<FactId>& facts, std::size_t limit) {
  for (std::size_t i = 0; i < facts.size(); ++i) {
    if (facts[i] >= limit) return false;
    if (i && facts[i - 1] >= facts[i]) return false;
  }
  return true;
}

void insertSorted(std::vector<FactId>& facts, FactId fact) {
  auto it = std::lower_bound(facts.begin(), facts.end(), fact);
  if (it == facts.end() || *it != fact) facts.insert(it, fact);
}

}  // namespace

std::string SymbolicTask::factName(FactId fact, const model::Domain* domain,
                                   const model::TaskSet* set) const {
  if (fact >= facts.size()) return "?";
  const Fact& f = facts[fact];
  std::string name;
  if (domain && f.predicate < domain->predicates.size())
    name = domain->nameOf(domain->predicates[f.predicate].name);
  else
    name = "f" + std::to_string(f.predicate);
  return (f.negated ? "not " : "") + name + argsText(f.args, domain, set);
}

std::string SymbolicTask::actionName(GroundActionId action, const model::Domain* domain,
                                     const model::TaskSet* set) const {
  if (action >= actions.size()) return "?";
  const GroundAction& a = actions[action];
  std::string name;
  if (domain && a.schema < domain->actions.size())
    name = domain->nameOf(domain->actions[a.schema].name);
  else
    name = "a" + std::to_string(a.schema);
  return name + argsText(a.args, domain, set);
}

model::GroundLiteral SymbolicTask::literal(FactId fact) const {
  model::GroundLiteral lit;
  if (fact >= facts.size()) return lit;
  lit.predicate = facts[fact].predicate;
  lit.args = facts[fact].args;
  lit.negated = facts[fact].negated;
  return lit;
}

std::vector<FactId> readingOrder(const SymbolicTask& task, std::vector<FactId> facts) {
  std::sort(facts.begin(), facts.end(), [&](FactId a, FactId b) {
    const Fact& x = task.facts[a];
    const Fact& y = task.facts[b];
    if (x.predicate != y.predicate) return x.predicate < y.predicate;
    if (x.args != y.args) return x.args < y.args;
    return x.negated < y.negated;
  });
  return facts;
}

std::string validate(const SymbolicTask& task) {
  const std::size_t n = task.facts.size();
  for (std::size_t f = 0; f < n; ++f) {
    const Fact& fact = task.facts[f];
    if (fact.complement == model::kNone) {
      if (fact.negated) return "complement fact " + std::to_string(f) + " has no atom";
      continue;
    }
    if (fact.complement >= n) return "fact " + std::to_string(f) + ": complement out of range";
    const Fact& other = task.facts[fact.complement];
    if (other.complement != f || other.negated == fact.negated)
      return "fact " + std::to_string(f) + ": complements are not paired";
  }
  if (!sortedUnique(task.init, n)) return "init is not sorted, unique and in range";
  for (std::size_t f = 0; f < n; ++f) {
    const Fact& fact = task.facts[f];
    if (fact.complement == model::kNone || fact.negated) continue;
    bool atom = std::binary_search(task.init.begin(), task.init.end(), FactId(f));
    bool complement = std::binary_search(task.init.begin(), task.init.end(), fact.complement);
    if (atom == complement) return "init disagrees with the complement of fact " + std::to_string(f);
  }
  for (std::size_t a = 0; a < task.actions.size(); ++a) {
    const GroundAction& action = task.actions[a];
    std::string where = "action " + std::to_string(a) + ": ";
    if (!sortedUnique(action.pre, n) || !sortedUnique(action.add, n) ||
        !sortedUnique(action.del, n))
      return where + "pre/add/del are not sorted, unique and in range";
    for (FactId d : action.del)
      if (std::binary_search(action.add.begin(), action.add.end(), d))
        return where + "deletes a fact it adds";
    if (!(action.cost >= 0)) return where + "negative cost";
    for (FactId f : action.add) {
      FactId c = task.facts[f].complement;
      if (c != model::kNone && !std::binary_search(action.del.begin(), action.del.end(), c))
        return where + "adds a fact but not deletes its complement";
    }
  }
  for (const Goal& goal : task.goals)
    if (!sortedUnique(goal.facts, n)) return "goal facts are not sorted, unique and in range";
  return {};
}

std::vector<FactId> addComplements(SymbolicTask& task, const std::vector<FactId>& atoms) {
  std::vector<FactId> result;
  std::vector<bool> fresh(task.facts.size(), false);  // atoms that get a complement now
  for (FactId atom : atoms) {
    if (task.facts.at(atom).complement != model::kNone) {
      result.push_back(task.facts[atom].complement);
      continue;
    }
    FactId complement = static_cast<FactId>(task.facts.size());
    Fact negative{task.facts[atom].predicate, task.facts[atom].args, true, atom};
    task.facts[atom].complement = complement;
    task.facts.push_back(std::move(negative));
    fresh[atom] = true;
    if (!std::binary_search(task.init.begin(), task.init.end(), atom))
      insertSorted(task.init, complement);
    result.push_back(complement);
  }
  // One pass over the actions: adding an atom deletes its complement, deleting it adds it.
  for (GroundAction& action : task.actions) {
    std::vector<FactId> new_add, new_del;
    for (FactId f : action.add)
      if (f < fresh.size() && fresh[f]) new_del.push_back(task.facts[f].complement);
    for (FactId f : action.del)
      if (f < fresh.size() && fresh[f]) new_add.push_back(task.facts[f].complement);
    for (FactId f : new_del) insertSorted(action.del, f);
    for (FactId f : new_add) insertSorted(action.add, f);
  }
  return result;
}

}  // namespace btgc::plan
