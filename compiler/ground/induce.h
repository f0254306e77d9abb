// Induction of an action model from execution evidence (how the contextual proposer fills holes).
//
// Trials whose policy ran through and changed something are grouped by their lifted effect
// (literals made true, made false, changes on unbound objects). A model is learned from a focus
// set F of such trials, in the manner of safe action model learning: pre = the literals true at
// the start of every trial in F, add = made true (and true at the end of all of F), del = made
// false (and false at the end of all of F). Each group seeds a focus set; groups whose merge
// keeps the add effects are merged in (which generalises pre); the model that no other trial
// contradicts and that explains the most trials wins. A trial contradicts a model when its
// start satisfies pre, its policy ran through, and its end does not satisfy the model. When
// contradictions remain, a negated precondition that separates them is tried.
//
// The clauses the user wrote (not holes) are kept as written; only holes are induced.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "compiler/ground/evidence.h"
#include "compiler/ground/schema.h"

namespace btgc::ground {

struct InductionOptions {
  // Literals the model must add (a planning context asks for them); empty: the model that
  // explains the most trials.
  std::vector<model::Literal> required_add;
  bool negative_preconditions = true;
  Relevance relevant;  // which atoms a wildcard delete may be contradicted by; empty: all
  std::function<void(const std::string&)> trace;  // the candidates considered, for --trace
};

struct Induction {
  std::optional<ActionModel> model;
  std::vector<std::size_t> focus;     // indices into the trials the model was learned from
  std::size_t covered = 0;            // trials that ran whose start satisfies pre
  std::size_t contradicting = 0;      // of them, those whose end does not fit the model
  // P(x, _) patterns made false in every focus trial: candidates for stale deletes.
  std::vector<Pattern> unbound_deletes;
  // A change on one unbound object in every focus trial, for a derived schema's extra
  // parameter: the pattern (exactly one `_`) and whether the atom was made true.
  struct Extension {
    Pattern pattern;
    bool added = false;
  };
  std::optional<Extension> extension;
  // An extension refused because its object would stand in for a parameter the policy is
  // given (displacedParameter): the pattern with that parameter in place of `_`, the start
  // trials should have for the model over the template's own parameters.
  std::optional<model::Literal> displaced;
  std::string why;  // when there is no model
};

Induction induce(const model::Domain& domain, const Schema& schema, const LiteralSpace& space,
                 const std::vector<LiftedTrial>& trials, const InductionOptions& options = {});

// The parameter a derived schema's extension would stand in for: one of the template's that
// fits the pattern in place of `_` while no effect of `model` names it. put_inside(r, x, c)
// probed while the hand held another object x2 put x2 where x would go: a parameter for x2
// takes the part of x, which then only sizes the spot, and the action goes wrong wherever x is
// not the held object's size. Returns the pattern with that parameter in place of `_`.
std::optional<model::Literal> displacedParameter(const model::Domain& domain,
                                                 const model::ActionSchema& schema,
                                                 const ActionModel& model, const Pattern& pattern);

// Whether a trial's end fits `model` given its start (pre \ del still true, add true, del
// false), on the literals of the space. Wildcard deletes are checked on the unbound atoms.
bool endFits(const model::Domain& domain, const model::ActionSchema& schema,
             const LiteralSpace& space, const LiftedTrial& trial, const ActionModel& model,
             const Relevance& relevant = {});

}  // namespace btgc::ground
