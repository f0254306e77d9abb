// A symbolic household as the "true world" of FakeTrialRunner, standing in for physics: movable
// objects rest on supports, sit inside receptacles or are held by one or two arms; doors are open
// or closed, devices on or off, vessels full, half full or empty; each arm reaches a set of
// fixtures (a mobile one wherever it last drove). Clear, HandEmpty, InReach and the like are
// derived from that, as the simulation's senses derive them from poses.
//
// Policies have hidden true effects with the physics the paper's experiments rely on: an object
// set onto an occupied block ends on the occupant; one put into a closed container ends on its
// lid; an object out of reach cannot be grasped; what is heavy needs two arms; an appliance only
// switches on with its door closed; a hyperparameter outside its working range misses.
//
// Predicates are recognised by name (On, Holding, HandEmpty, Clear, In, InReach, IsOpen,
// IsClosed, IsSwitchedOn, IsSwitchedOff, IsFull, IsHalfFull, IsEmpty), policy templates by name
// (tabletop_policies.cpp); anything else is not sensed, or fails.
#pragma once

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "compiler/ground/testing/fake_trial_runner.h"

namespace btgc::ground::testing {

struct TabletopRules {
  // Supports with room for any number of objects. Default: fixtures (scene boxes, and symbolic
  // objects that are not movable).
  std::set<std::string> unlimited;
  std::set<std::pair<std::string, std::string>> out_of_reach;  // (arm, object)
  // Objects only two arms together can carry. Default: bins, and scene objects over 3 kg.
  std::set<std::string> heavy;
  // A hyperparameter outside [lo, hi] makes the policy miss (error = distance to the range).
  struct GoodRange {
    std::string policy, param;
    double lo = 0, hi = 0;
  };
  std::vector<GoodRange> good_ranges;
  double noise = 0;  // probability that any policy fails at random
  // A grasp with a full hand opens it first, as the Simbody policies do: what it held drops to
  // the floor (default: the grasp fails and nothing moves).
  bool grasp_opens_first = false;
  // A place or a put sets down whatever the hand holds, where x would go, as the Simbody
  // policies do (x only sizes the spot; default: a place of an object the hand does not hold
  // moves an empty hand).
  bool places_what_is_held = false;
  // Trials are watched as in Simbody, and a door swings through ajar: opening, IsClosed(c)
  // reads false at 1 s and IsOpen(c) true at 2 s (closing the other way round); every other
  // change at 2 s (default: unwatched trials).
  bool doors_swing = false;
};

class TabletopWorld : public FakeWorld {
 public:
  TabletopWorld(const model::Domain& domain, TabletopRules rules = {});
  ~TabletopWorld() override;

  std::optional<State> realize(const TrialRequest& request, std::mt19937_64& rng,
                               std::string& problem) const override;
  FakeOutcome execute(const TrialRequest& request, const State& start,
                      std::mt19937_64& rng) const override;
  bool senses(model::PredicateId predicate) const override;

  struct Vocabulary;  // tabletop_model.h
  const Vocabulary& vocabulary() const { return *vocabulary_; }
  const TabletopRules& rules() const { return rules_; }
  const model::Domain& domain() const { return domain_; }

 private:
  const model::Domain& domain_;
  TabletopRules rules_;
  std::unique_ptr<Vocabulary> vocabulary_;
};

}  // namespace btgc::ground::testing
