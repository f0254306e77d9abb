// The symbolic household's state and rules, shared by its set-up (tabletop_world.cpp) and its
// policies (tabletop_policies.cpp). Private to compiler/ground/testing.
#pragma once

#include <set>
#include <vector>

#include "compiler/ground/testing/tabletop_world.h"

namespace btgc::ground::testing {

using model::ObjectIndex;
using model::PredicateId;

struct TabletopWorld::Vocabulary {
  PredicateId on = model::kNone, holding = model::kNone, hand_empty = model::kNone,
              clear = model::kNone, in = model::kNone, in_reach = model::kNone,
              is_open = model::kNone, is_closed = model::kNone, switched_on = model::kNone,
              switched_off = model::kNone, full = model::kNone, half = model::kNone,
              empty = model::kNone;
  bool mobile = false;  // the domain can drive an arm's base (a navigate_to template)
  struct Roles {
    std::vector<bool> movable, support, arm, door, switchable, vessel, bin, unlimited, heavy;
    std::vector<std::set<ObjectIndex>> default_reach;  // per arm: the fixtures it reaches
    std::set<std::pair<ObjectIndex, ObjectIndex>> out_of_reach;
  };
  std::vector<Roles> roles;  // per task set
};

// Where an object is: nowhere (not movable), on a support, inside a receptacle, or in hands.
struct Place {
  enum class Kind : std::uint8_t { None, On, In, Held } kind = Kind::None;
  ObjectIndex where = model::kNone;  // On: the support; In: the receptacle
  // The arms holding it, sorted: Held, or gripping it where it stands On or In (end_grip).
  std::vector<ObjectIndex> holders;
};

struct Arrangement {
  std::vector<Place> place;                  // per object
  std::vector<bool> open, on;                // per object: doors, switches
  std::vector<int> level;                    // per object: 0 empty, 1 half, 2 full (vessels)
  std::vector<std::set<ObjectIndex>> reach;  // per arm: the fixtures it reaches
};

class TabletopModel {
 public:
  TabletopModel(const model::Domain& d, const model::TaskSet& set,
                const TabletopWorld::Vocabulary& v, std::size_t set_index)
      : d_(d), set_(set), v_(v), r_(v.roles.at(set_index)) {}

  std::size_t size() const { return set_.objects.size(); }
  const TabletopWorld::Vocabulary& vocabulary() const { return v_; }
  const model::TaskSet& taskSet() const { return set_; }

  bool isArm(ObjectIndex o) const { return r_.arm[o]; }
  bool isMovable(ObjectIndex o) const { return r_.movable[o]; }
  bool isSupport(ObjectIndex o) const { return r_.support[o]; }
  bool hasDoor(ObjectIndex o) const { return r_.door[o]; }
  bool isSwitchable(ObjectIndex o) const { return r_.switchable[o]; }
  bool isVessel(ObjectIndex o) const { return r_.vessel[o]; }
  bool isReceptacle(ObjectIndex o) const { return r_.door[o] || r_.bin[o]; }
  bool isHeavy(ObjectIndex o) const { return r_.heavy[o]; }
  bool isMobile() const { return v_.mobile; }

  std::vector<ObjectIndex> onTop(const Arrangement& w, ObjectIndex s) const;
  bool clear(const Arrangement& w, ObjectIndex s) const { return onTop(w, s).empty(); }
  bool handEmpty(const Arrangement& w, ObjectIndex arm) const;
  bool holds(const Arrangement& w, ObjectIndex arm, ObjectIndex x) const;
  bool hasRoom(const Arrangement& w, ObjectIndex s) const { return r_.unlimited[s] || clear(w, s); }
  bool wouldCycle(const Arrangement& w, ObjectIndex x, ObjectIndex s) const;
  // An arm reaches a fixture in its reach set, an object through what it rests on or is in, and
  // what it holds; never an object a rule (or the init) puts out of reach.
  bool reaches(const Arrangement& w, ObjectIndex arm, ObjectIndex o) const;

  Arrangement empty() const;
  State encode(const Arrangement& w) const;
  // The arrangement a state describes; nullopt when it is not one (an object in two places, a
  // movable object nowhere, a vessel without a level).
  std::optional<Arrangement> decode(const State& s) const;

 private:
  bool fits(PredicateId p, const std::vector<ObjectIndex>& args) const;
  const model::Domain& d_;
  const model::TaskSet& set_;
  const TabletopWorld::Vocabulary& v_;
  const TabletopWorld::Vocabulary::Roles& r_;
};

}  // namespace btgc::ground::testing
