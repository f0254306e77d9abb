// Symbolic states as the grounding engine sees them: sets of ground atoms of one task set, as a
// trial senses them in the world or as the planner's closed-world initial state declares them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "compiler/model/domain.h"

namespace btgc::ground {

// P(o1, ..., ok) over a task set's objects. Ordered by predicate, then arguments.
struct Atom {
  model::PredicateId predicate = model::kNone;
  std::vector<model::ObjectIndex> args;

  bool operator==(const Atom& o) const { return predicate == o.predicate && args == o.args; }
  bool operator!=(const Atom& o) const { return !(*this == o); }
  bool operator<(const Atom& o) const {
    return predicate != o.predicate ? predicate < o.predicate : args < o.args;
  }
};

// A closed-world state: the atoms that hold, sorted and unique. Everything else is false.
class State {
 public:
  State() = default;
  explicit State(std::vector<Atom> atoms);  // sorts and removes duplicates

  bool holds(const Atom& atom) const;
  void insert(const Atom& atom);
  void erase(const Atom& atom);
  const std::vector<Atom>& atoms() const { return atoms_; }
  std::size_t size() const { return atoms_.size(); }
  bool empty() const { return atoms_.empty(); }
  bool operator==(const State& o) const { return atoms_ == o.atoms_; }
  bool operator!=(const State& o) const { return atoms_ != o.atoms_; }
  bool operator<(const State& o) const { return atoms_ < o.atoms_; }

  // Whether every literal holds: a positive one is in the state, a negated one is not.
  bool satisfies(const std::vector<model::GroundLiteral>& literals) const;
  // Keeps only atoms whose predicate `keep` accepts.
  template <typename Predicate>
  State filtered(Predicate keep) const {
    State out;
    for (const Atom& a : atoms_)
      if (keep(a.predicate)) out.atoms_.push_back(a);
    return out;
  }

 private:
  std::vector<Atom> atoms_;
};

Atom toAtom(const model::GroundLiteral& literal);  // drops the sign
model::GroundLiteral toLiteral(const Atom& atom, bool negated = false);
// The positive literals of a task set's declared initial state (negated init entries state the
// closed-world default and add nothing).
State initialState(const model::TaskSet& set);

// "On(a, b)" with the task set's object names.
std::string atomText(const model::Domain& domain, const model::TaskSet& set, const Atom& atom);
// "{HandEmpty(panda), On(a, table)}".
std::string stateText(const model::Domain& domain, const model::TaskSet& set, const State& state);

// Every ground atom of `predicate` over the task set's objects whose types fit its parameters.
std::vector<Atom> allAtoms(const model::Domain& domain, const model::TaskSet& set,
                           model::PredicateId predicate);

}  // namespace btgc::ground
