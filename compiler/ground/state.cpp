#include "compiler/ground/state.h"

#include <algorithm>

namespace btgc::ground {

State::State(std::vector<Atom> atoms) : atoms_(std::move(atoms)) {
  std::sort(atoms_.begin(), atoms_.end());
  atoms_.erase(std::unique(atoms_.begin(), atoms_.end()), atoms_.end());
}

bool State::holds(const Atom& atom) const {
  return std::binary_search(atoms_.begin(), atoms_.end(), atom);
}

void State::insert(const Atom& atom) {
  auto it = std::lower_bound(atoms_.begin(), atoms_.end(), atom);
  if (it == atoms_.end() || *it != atom) atoms_.insert(it, atom);
}

void State::erase(const Atom& atom) {
  auto it = std::lower_bound(atoms_.begin(), atoms_.end(), atom);
  if (it != atoms_.end() && *it == atom) atoms_.erase(it);
}

bool State::satisfies(const std::vector<model::GroundLiteral>& literals) const {
  for (const model::GroundLiteral& lit : literals)
    if (holds(toAtom(lit)) == lit.negated) return false;
  return true;
}

Atom toAtom(const model::GroundLiteral& literal) { return Atom{literal.predicate, literal.args}; }

model::GroundLiteral toLiteral(const Atom& atom, bool negated) {
  model::GroundLiteral lit;
  lit.predicate = atom.predicate;
  lit.args = atom.args;
  lit.negated = negated;
  return lit;
}

State initialState(const model::TaskSet& set) {
  std::vector<Atom> atoms;
  for (const model::GroundLiteral& lit : set.init)
    if (!lit.negated) atoms.push_back(toAtom(lit));
  return State(std::move(atoms));
}

std::string atomText(const model::Domain& domain, const model::TaskSet& set, const Atom& atom) {
  return domain.toString(toLiteral(atom), set);
}

std::string stateText(const model::Domain& domain, const model::TaskSet& set, const State& state) {
  std::string out = "{";
  for (std::size_t i = 0; i < state.atoms().size(); ++i) {
    if (i) out += ", ";
    out += atomText(domain, set, state.atoms()[i]);
  }
  return out + "}";
}

std::vector<Atom> allAtoms(const model::Domain& domain, const model::TaskSet& set,
                           model::PredicateId predicate) {
  const model::Predicate& pred = domain.predicates.at(predicate);
  std::vector<std::vector<model::ObjectIndex>> choices;
  for (const model::Parameter& p : pred.params) {
    choices.push_back(domain.objectsOfType(set, p.type.object_type));
    if (choices.back().empty()) return {};
  }
  std::vector<Atom> out;
  std::vector<std::size_t> at(choices.size(), 0);
  while (true) {
    Atom atom{predicate, {}};
    for (std::size_t i = 0; i < choices.size(); ++i) atom.args.push_back(choices[i][at[i]]);
    out.push_back(std::move(atom));
    std::size_t i = 0;
    while (i < at.size() && ++at[i] == choices[i].size()) at[i++] = 0;
    if (i == at.size()) break;
  }
  return out;
}

}  // namespace btgc::ground
