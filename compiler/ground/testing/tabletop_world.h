// A symbolic tabletop as the "true world" of FakeTrialRunner: movable objects rest on supports,
// sit inside containers or are held by arms; Clear, HandEmpty and the like are derived from that,
// as the simulation's senses derive them from poses. Policies have hidden true effects that
// follow the physics the paper's defects rely on: placing onto an occupied block leaves the
// object on the occupant, putting into a closed container leaves it on the lid, an object out of
// reach cannot be grasped, a heavy object needs two arms, and a hyperparameter outside its
// working range makes the motion miss.
//
// Predicates are recognised by name (On, Holding, HandEmpty, Clear, IsOpen, IsClosed, In,
// InReach), policies by name (see tabletop_world.cpp); anything else is not sensed / fails.
#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "compiler/ground/testing/fake_trial_runner.h"

namespace btgc::ground::testing {

struct TabletopRules {
  // Supports with room for any number of objects. Default: scene fixtures that are boxes (tables).
  std::set<std::string> unlimited;
  std::set<std::pair<std::string, std::string>> out_of_reach;  // (arm, object)
  std::set<std::string> heavy;  // objects that only two arms together can carry
  // A hyperparameter outside [lo, hi] makes the policy miss (error = distance to the range).
  struct GoodRange {
    std::string policy, param;
    double lo = 0, hi = 0;
  };
  std::vector<GoodRange> good_ranges;
  double noise = 0;  // probability that any policy fails at random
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

  struct Arrangement;  // tabletop_world.cpp
  struct Vocabulary;

 private:
  const model::Domain& domain_;
  TabletopRules rules_;
  std::unique_ptr<Vocabulary> vocabulary_;
};

}  // namespace btgc::ground::testing
