#include "compiler/ground/evidence.h"

#include <algorithm>

namespace btgc::ground {

using model::Literal;
using model::ObjectIndex;
using model::Term;

bool LiftedTrial::changed() const {
  return start != end || !unbound_added.empty() || !unbound_deleted.empty();
}

namespace {

// The atom as a pattern: bound arguments become parameters, the others `_`. nullopt when no
// argument is bound (the change has nothing to do with this action's objects) or a bound
// argument's parameter type does not fit.
std::optional<Pattern> patternOf(const Atom& atom, const std::vector<ObjectIndex>& binding,
                                 const model::Domain& domain, const model::ActionSchema& schema) {
  const model::Predicate& pred = domain.predicates.at(atom.predicate);
  Pattern p;
  p.predicate = atom.predicate;
  bool any_bound = false;
  for (std::size_t i = 0; i < atom.args.size(); ++i) {
    auto it = std::find(binding.begin(), binding.end(), atom.args[i]);
    if (it == binding.end()) {
      p.args.push_back(Term{Term::Kind::Wildcard, 0, {}});
      continue;
    }
    auto param = static_cast<std::uint32_t>(it - binding.begin());
    if (!domain.isSubtype(schema.params[param].type.object_type, pred.params[i].type.object_type))
      return std::nullopt;
    p.args.push_back(Term{Term::Kind::Param, param, {}});
    any_bound = true;
  }
  if (!any_bound) return std::nullopt;
  return p;
}

}  // namespace

LiftedTrial lift(const model::Domain& domain, const model::ActionSchema& schema,
                 const LiteralSpace& space, const TrialRecord& record, const Relevance& relevant) {
  return lift(domain, schema, space, record, relevant, record.binding);
}

LiftedTrial lift(const model::Domain& domain, const model::ActionSchema& schema,
                 const LiteralSpace& space, const TrialRecord& record, const Relevance& relevant,
                 const std::vector<ObjectIndex>& binding) {
  const model::TaskSet& set = domain.task_sets.at(record.task_set);
  LiftedTrial out;
  out.record = &record;
  out.binding = binding;
  out.start.assign(space.literals.size(), false);
  out.end.assign(space.literals.size(), false);
  const TrialResult& r = record.result;
  for (std::size_t i = 0; i < space.literals.size(); ++i) {
    std::optional<Atom> atom = groundLiteral(space.literals[i], binding, domain, set);
    if (!atom) continue;
    out.start[i] = r.start.holds(*atom);
    out.end[i] = r.end.holds(*atom);
  }
  auto observe = [&](const Atom& a) { return relevant(record.task_set, a); };
  auto unbound = [&](const Atom& a) {
    return !liftAtom(a, binding, domain, schema).has_value();
  };
  for (const Atom& a : r.end.atoms())
    if (observe(a) && !r.start.holds(a) && unbound(a))
      if (auto p = patternOf(a, binding, domain, schema)) {
        out.unbound_added.push_back(*p);
        out.unbound_added_atoms.push_back(a);
      }
  for (const Atom& a : r.start.atoms())
    if (observe(a) && !r.end.holds(a) && unbound(a))
      if (auto p = patternOf(a, binding, domain, schema)) {
        out.unbound_deleted.push_back(*p);
        out.unbound_deleted_atoms.push_back(a);
      }
  return out;
}

std::optional<std::size_t> indexOf(const LiteralSpace& space, const Literal& literal) {
  Literal positive = literal;
  positive.negated = false;
  for (std::size_t i = 0; i < space.literals.size(); ++i)
    if (sameLiteral(space.literals[i], positive)) return i;
  return std::nullopt;
}

bool satisfiesLifted(const LiteralSpace& space, const std::vector<bool>& values,
                     const std::vector<Literal>& literals) {
  for (const Literal& lit : literals) {
    std::optional<std::size_t> i = indexOf(space, lit);
    if (!i) continue;
    if (values[*i] == lit.negated) return false;
  }
  return true;
}

}  // namespace btgc::ground
