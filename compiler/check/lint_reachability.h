// Internal to compiler/check: which atoms the action models can make true, for lint W002/W003.
// Matching is by unification over parameter types, not by names: Holding(r, x) added by an
// action with x: block can satisfy a precondition Holding(r, y) with y: movable, because some
// object can be both. Repeated variables are ignored, so the test over-approximates and a
// warning means "certainly never", not "maybe never".
#pragma once

#include "compiler/model/domain.h"

namespace btgc::lint {

class Reachability {
 public:
  explicit Reachability(const model::Domain& domain);

  // True when some action's add: is a hole `?`: anything may be added, so W002/W003 are off.
  bool anyAddIsHole() const { return any_add_hole_; }
  // Some action adds an atom that unifies with `pre` of `action`, or some task set's init holds one.
  bool reachable(const model::ActionSchema& action, const model::Literal& pre) const;
  bool holdsInitially(const model::TaskSet& set, const model::GroundLiteral& atom) const;
  // Some action adds an atom that unifies with the ground `atom` of `set`.
  bool addable(const model::TaskSet& set, const model::GroundLiteral& atom) const;

 private:
  // The type of a term of `action` (for a constant: of the first object of that name).
  std::optional<model::TypeId> termType(const model::ActionSchema& action,
                                        const model::Term& term) const;
  bool termsUnify(const model::ActionSchema& a, const model::Term& x,
                  const model::ActionSchema& b, const model::Term& y) const;
  // Whether `object` of `set` can instantiate `term` of `action`.
  bool objectFits(const model::TaskSet& set, model::ObjectIndex object,
                  const model::ActionSchema& action, const model::Term& term) const;

  const model::Domain& d_;
  bool any_add_hole_ = false;
};

}  // namespace btgc::lint
