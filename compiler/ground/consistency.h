// The consistency check of one trial against a candidate model (the paper's Alg. 2 line 9 and
// its Definition of consistency): started where pre holds, the policy ran through, and the end
// state contains pre ∪ add \ del and none of del. Other atoms that changed are reported: an atom
// the model does not delete but the policy made false is a stale belief the planner would rely
// on (the refiner turns a systematic one into a delete).
#pragma once

#include <string>
#include <vector>

#include "compiler/ground/evidence.h"
#include "compiler/ground/schema.h"

namespace btgc::ground {

struct TrialVerdict {
  bool applicable = false;  // the sensed start satisfies pre (observable literals)
  bool consistent = false;  // applicable, the policy ran through, and the end fits
  // An effect of the model happened: an add atom false at the start held at the end, or a
  // deleted atom that held was gone. A consistent trial where none did (a place with an empty
  // hand, of an object that stood there already) shows nothing about what the action needs.
  bool effected = false;
  std::vector<model::GroundLiteral> unmet;  // expected at the end and not so (negated: del)
  std::vector<Atom> undeclared_deletes;     // true at the start, false at the end, not in del
  std::vector<Atom> undeclared_adds;        // false at the start, true at the end, not in add
  // Preconditions the policy made false while it ran, before any of the effects still to come
  // held: a reactive tree halts the action there (Put by pick_and_place, whose grasp empties no
  // hand: HandEmpty(r) goes false mid-way; Open with IsClosed(c), which it deletes as the door
  // starts to move). Such a trial is not consistent.
  std::vector<Atom> interrupted;
};

// Atoms `relevant` rejects are not checked and not listed (the model does not speak of them).
TrialVerdict judge(const model::Domain& domain, const model::ActionSchema& schema,
                   const ActionModel& model, const TrialRecord& record, const Relevance& relevant);

// Whether the atom read false while the trial's policy ran, before the first of the model's add
// effects still to come held: as a precondition, a reactive tree would halt the action for it.
// Unwatched trials (the symbolic world) break none.
bool brokenBeforeEffects(const model::Domain& domain, const ActionModel& model,
                         const TrialRecord& record, const Atom& atom, const Relevance& relevant);

// The ground instances of a model's clause under a binding (wildcard deletes expanded over the
// atoms of `state` that match them).
std::vector<Atom> groundClause(const model::Domain& domain, const model::TaskSet& set,
                               const std::vector<model::Literal>& clause,
                               const std::vector<model::ObjectIndex>& binding,
                               const State& state, bool positive_only = true);

}  // namespace btgc::ground
