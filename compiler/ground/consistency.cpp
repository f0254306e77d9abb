#include "compiler/ground/consistency.h"

#include <algorithm>
#include <limits>

namespace btgc::ground {

using model::Literal;
using model::Term;

std::vector<Atom> groundClause(const model::Domain& domain, const model::TaskSet& set,
                               const std::vector<Literal>& clause,
                               const std::vector<model::ObjectIndex>& binding, const State& state,
                               bool positive_only) {
  std::vector<Atom> out;
  for (const Literal& lit : clause) {
    if (positive_only && lit.negated) continue;
    if (hasWildcard(lit)) {
      for (const Atom& a : state.atoms())
        if (matches(lit, a, binding, domain, set)) out.push_back(a);
      continue;
    }
    if (std::optional<Atom> a = groundLiteral(lit, binding, domain, set)) out.push_back(*a);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

namespace {

double firstTime(const std::vector<std::pair<Atom, double>>& times, const Atom& a) {
  for (const auto& [atom, t] : times)
    if (atom == a) return t;
  return std::numeric_limits<double>::infinity();
}

// When the first add effect still to come held: the tree stops watching the preconditions then.
double firstEffectTime(const std::vector<Atom>& add, const TrialRecord& record,
                       const Relevance& relevant) {
  double at = std::numeric_limits<double>::infinity();
  for (const Atom& a : add)
    if (relevant(record.task_set, a) && !record.result.start.holds(a))
      at = std::min(at, firstTime(record.result.first_true, a));
  return at;
}

}  // namespace

bool brokenBeforeEffects(const model::Domain& domain, const ActionModel& model,
                         const TrialRecord& record, const Atom& atom, const Relevance& relevant) {
  if (record.result.first_false.empty()) return false;
  const model::TaskSet& set = domain.task_sets.at(record.task_set);
  const std::vector<Atom> add = groundClause(domain, set, model.add, record.binding, record.result.end);
  return firstTime(record.result.first_false, atom) < firstEffectTime(add, record, relevant);
}

TrialVerdict judge(const model::Domain& domain, const model::ActionSchema& schema,
                   const ActionModel& model, const TrialRecord& record, const Relevance& relevant) {
  const model::TaskSet& set = domain.task_sets.at(record.task_set);
  const TrialResult& r = record.result;
  auto seen = [&](const Atom& a) { return relevant(record.task_set, a); };
  TrialVerdict v;
  if (!r.realized) return v;

  v.applicable = true;
  for (const Literal& lit : model.pre) {
    std::optional<Atom> a = groundLiteral(lit, record.binding, domain, set);
    if (a && !seen(*a)) continue;
    bool holds = a && r.start.holds(*a);
    if (holds == lit.negated) v.applicable = false;
  }

  std::vector<Atom> add = groundClause(domain, set, model.add, record.binding, r.end);
  // Wildcards delete what held before the action.
  std::vector<Atom> del = groundClause(domain, set, model.del, record.binding, r.start);
  std::vector<Atom> pre = groundClause(domain, set, model.pre, record.binding, r.start);
  auto in = [](const std::vector<Atom>& v, const Atom& a) {
    return std::binary_search(v.begin(), v.end(), a);
  };
  for (const Atom& a : add)
    if (seen(a) && !r.end.holds(a)) v.unmet.push_back(toLiteral(a));
  for (const Atom& a : pre)
    if (seen(a) && !in(del, a) && !in(add, a) && !r.end.holds(a))
      v.unmet.push_back(toLiteral(a));
  for (const Atom& a : del)
    if (seen(a) && !in(add, a) && r.end.holds(a)) v.unmet.push_back(toLiteral(a, true));
  // A precondition the model deletes counts too: the tree watches it all the same (an Open
  // that needs IsClosed(c) is halted as the door leaves its frame, long before IsOpen(c)).
  // One that goes with the effect (HandEmpty(r) with Holding(r, x)) reads false at that tick.
  if (!r.first_false.empty()) {
    const double effect_at = firstEffectTime(add, record, relevant);
    for (const Atom& a : pre)
      if (seen(a) && firstTime(r.first_false, a) < effect_at) v.interrupted.push_back(a);
  }
  v.consistent = v.applicable && r.policy_succeeded && v.unmet.empty() && v.interrupted.empty();
  for (const Atom& a : add) v.effected = v.effected || (seen(a) && !r.start.holds(a) && r.end.holds(a));
  for (const Atom& a : del)
    v.effected = v.effected || (seen(a) && !in(add, a) && r.start.holds(a) && !r.end.holds(a));

  for (const Atom& a : r.start.atoms())
    if (seen(a) && !r.end.holds(a) && !in(del, a)) v.undeclared_deletes.push_back(a);
  for (const Atom& a : r.end.atoms())
    if (seen(a) && !r.start.holds(a) && !in(add, a)) v.undeclared_adds.push_back(a);
  (void)schema;
  return v;
}

}  // namespace btgc::ground
