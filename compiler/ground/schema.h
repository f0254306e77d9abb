// Action schemas as the grounding engine works on them, and the lifted models it proposes.
//
// A schema is a user's `action` declaration (whose pre/add/del may be holes `?`) or, for a
// domain without action models, one derived from a policy template: its typed parameters, all
// three clauses holes, that template as its only policy. An ActionModel is one candidate for the
// three clauses: literals over the schema's parameters (and, in del, `_` wildcards).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "compiler/ground/state.h"
#include "compiler/model/domain.h"

namespace btgc::ground {

struct ActionModel {
  std::vector<model::Literal> pre, add, del;

  bool operator==(const ActionModel& o) const;
  bool operator!=(const ActionModel& o) const { return !(*this == o); }
};

bool sameLiteral(const model::Literal& a, const model::Literal& b);  // ignores spans
bool literalLess(const model::Literal& a, const model::Literal& b);
bool contains(const std::vector<model::Literal>& list, const model::Literal& lit);
void erase(std::vector<model::Literal>& list, const model::Literal& lit);  // every copy of it
// How many of the literal's arguments are `_` (a pattern over an object the action does not bind).
std::size_t wildcardCount(const model::Literal& lit);
inline bool hasWildcard(const model::Literal& lit) { return wildcardCount(lit) > 0; }
// Whether `pre` as a precondition would ask for the model's own effect: a literal it adds, or
// the absence of one it deletes. The effect would then promise nothing (a place that needs the
// object already where it puts it achieves no On for a plan), so no refinement adds it.
bool requiresOwnEffect(const ActionModel& model, const model::Literal& pre);
// Whether the pattern is a delete of `del` with `_` where that one names a parameter
// (Holding(_, x) beside Holding(r, x)): the unbound object plays the bound one's part.
bool widensDelete(const std::vector<model::Literal>& del, const model::Literal& pattern);
// Sorts each clause, drops duplicates and spans, and removes deletes that are also added.
void canonicalize(ActionModel& model);

struct Schema {
  model::ActionSchema decl;             // name, params, clauses as given (holes), policies, cost
  model::ActionId source = model::kNone;  // the input domain's action, kNone when derived
  bool derived = false;                 // made from a policy template
  // Parameters gained for an object it does not bind (a typed copy counts only its own; the
  // cache key leaves out the last `extensions` parameters of a derived schema).
  std::size_t extensions = 0;
  bool specialized = false;             // a copy of another with a parameter's type narrowed
  // A copy for another mode of the policy (PourInto_IsHalfFull), specialized too. A variant
  // gets no variants and no typed copies of its own: the situations would multiply.
  bool variant = false;

  // A derived schema gains at most one parameter (see ContextualProposer::requireAddOfType for
  // the copy that may gain one more).
  bool extendable() const { return derived && extensions == 0; }

  const std::string& name(const model::Domain& d) const { return d.nameOf(decl.name); }
  bool hasHoles() const { return decl.pre.hole || decl.add.hole || decl.del.hole; }
  // The clauses the user wrote (not holes), as a model: the part grounding must respect.
  ActionModel given() const;
};

// The user's action schemas; when the domain declares none, one per policy template that the
// task sets' objects can bind (named after it: top_grasp -> TopGrasp; the name is interned in
// `domain`, the engine's working copy).
std::vector<Schema> schemasOf(model::Domain& domain);

// "pre: HandEmpty(r), On(x, s); add: Holding(r, x); del: HandEmpty(r), On(x, s)".
std::string modelText(const model::Domain& domain, const model::ActionSchema& schema,
                      const ActionModel& model);
std::string literalText(const model::Domain& domain, const model::ActionSchema& schema,
                        const model::Literal& literal);
// "Stack(panda, a, b)".
std::string bindingText(const model::Domain& domain, const model::TaskSet& set,
                        const model::ActionSchema& schema,
                        const std::vector<model::ObjectIndex>& binding);

// ---------- between lifted and ground

// The ground atom of a literal under a binding; nullopt for a wildcard or a constant the task
// set lacks.
std::optional<Atom> groundLiteral(const model::Literal& literal,
                                  const std::vector<model::ObjectIndex>& binding,
                                  const model::Domain& domain, const model::TaskSet& set);
// Whether `atom` is an instance of `literal` (wildcards match anything) under the binding.
bool matches(const model::Literal& literal, const Atom& atom,
             const std::vector<model::ObjectIndex>& binding, const model::Domain& domain,
             const model::TaskSet& set);
// The literal over parameters that names `atom` under an injective binding; nullopt when an
// argument is not bound, or when the parameter's type does not fit the predicate.
std::optional<model::Literal> liftAtom(const Atom& atom,
                                       const std::vector<model::ObjectIndex>& binding,
                                       const model::Domain& domain,
                                       const model::ActionSchema& schema);
// Every type-correct binding of the schema's parameters to distinct task-set objects.
std::vector<std::vector<model::ObjectIndex>> bindings(const model::Domain& domain,
                                                      const model::TaskSet& set,
                                                      const model::ActionSchema& schema);
// The objects a policy template receives when the action runs with `binding` (by name).
std::optional<std::vector<model::ObjectIndex>> policyObjects(
    const model::Domain& domain, const model::ActionSchema& schema, model::PolicyId policy,
    const std::vector<model::ObjectIndex>& binding);

// ---------- the model space

// The literals a model of `schema` may use: every predicate in `vocabulary` over every tuple of
// the schema's parameters whose types fit, and for del the same with `_` in place of all but
// the parameters (stale deletes). This is the typed model space of the paper's H_P: its size is
// 2^(3 * literals.size()).
struct LiteralSpace {
  std::vector<model::Literal> literals;
  std::vector<model::Literal> wildcards;
};
LiteralSpace literalSpace(const model::Domain& domain, const model::ActionSchema& schema,
                          const std::vector<bool>& vocabulary,
                          const std::function<bool(const model::Literal&)>& admit = {});

}  // namespace btgc::ground
