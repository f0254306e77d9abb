#include "compiler/check/lint_reachability.h"

namespace btgc::lint {

using namespace model;

Reachability::Reachability(const Domain& domain) : d_(domain) {
  for (const ActionSchema& a : d_.actions) any_add_hole_ = any_add_hole_ || a.add.hole;
}

std::optional<TypeId> Reachability::termType(const ActionSchema& action, const Term& term) const {
  if (term.kind == Term::Kind::Param && term.param < action.params.size())
    return action.params[term.param].type.object_type;
  if (term.kind == Term::Kind::Constant) {
    for (const TaskSet& s : d_.task_sets)
      if (auto o = s.findObject(term.constant)) return s.objects[*o].type;
    for (const Scene& s : d_.scenes)
      for (const SceneBody& b : s.bodies)
        if (b.name == term.constant) return b.type;
  }
  return std::nullopt;  // a wildcard, or unknown: matches anything
}

bool Reachability::termsUnify(const ActionSchema& a, const Term& x, const ActionSchema& b,
                              const Term& y) const {
  if (x.kind == Term::Kind::Constant && y.kind == Term::Kind::Constant) return x.constant == y.constant;
  auto tx = termType(a, x), ty = termType(b, y);
  if (!tx || !ty) return true;
  // A constant has exactly its type; a parameter ranges over the subtypes of its type.
  if (x.kind == Term::Kind::Constant) return d_.isSubtype(*tx, *ty);
  if (y.kind == Term::Kind::Constant) return d_.isSubtype(*ty, *tx);
  return d_.isSubtype(*tx, *ty) || d_.isSubtype(*ty, *tx);  // single inheritance: overlap
}

bool Reachability::objectFits(const TaskSet& set, ObjectIndex object, const ActionSchema& action,
                              const Term& term) const {
  if (object >= set.objects.size()) return true;
  if (term.kind == Term::Kind::Constant) return set.objects[object].name == term.constant;
  auto t = termType(action, term);
  return !t || d_.isSubtype(set.objects[object].type, *t);
}

bool Reachability::reachable(const ActionSchema& action, const Literal& pre) const {
  for (const ActionSchema& other : d_.actions)
    for (const Literal& add : other.add.literals) {
      if (add.predicate != pre.predicate || add.args.size() != pre.args.size()) continue;
      bool unify = true;
      for (std::size_t i = 0; i < pre.args.size() && unify; ++i)
        unify = termsUnify(action, pre.args[i], other, add.args[i]);
      if (unify) return true;
    }
  for (const TaskSet& set : d_.task_sets)
    for (const GroundLiteral& atom : set.init) {
      if (atom.predicate != pre.predicate || atom.args.size() != pre.args.size()) continue;
      bool fits = true;
      for (std::size_t i = 0; i < pre.args.size() && fits; ++i)
        fits = objectFits(set, atom.args[i], action, pre.args[i]);
      if (fits) return true;
    }
  return false;
}

bool Reachability::holdsInitially(const TaskSet& set, const GroundLiteral& atom) const {
  for (const GroundLiteral& init : set.init)
    if (init.predicate == atom.predicate && init.args == atom.args) return true;
  return false;
}

bool Reachability::addable(const TaskSet& set, const GroundLiteral& atom) const {
  for (const ActionSchema& action : d_.actions)
    for (const Literal& add : action.add.literals) {
      if (add.predicate != atom.predicate || add.args.size() != atom.args.size()) continue;
      bool fits = true;
      for (std::size_t i = 0; i < atom.args.size() && fits; ++i)
        fits = objectFits(set, atom.args[i], action, add.args[i]);
      if (fits) return true;
    }
  return false;
}

}  // namespace btgc::lint
