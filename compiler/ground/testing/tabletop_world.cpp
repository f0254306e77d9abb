#include "compiler/ground/testing/tabletop_world.h"

#include <algorithm>
#include <functional>

namespace btgc::ground::testing {

using model::kNone;
using model::ObjectIndex;
using model::PredicateId;

// Where one object is: nowhere (not movable), on a support, inside a container, or in hands.
struct Place {
  enum class Kind : std::uint8_t { None, On, In, Held } kind = Kind::None;
  ObjectIndex where = kNone;          // On: the support; In: the container
  std::vector<ObjectIndex> holders;   // Held: the arms, sorted
};

struct TabletopWorld::Arrangement {
  std::vector<Place> place;  // per object
  std::vector<bool> open;    // per object (containers)
};

struct TabletopWorld::Vocabulary {
  PredicateId on = kNone, holding = kNone, hand_empty = kNone, clear = kNone, is_open = kNone,
              is_closed = kNone, in = kNone, in_reach = kNone;
  struct Roles {
    std::vector<bool> movable, support, arm, container, unlimited, heavy;
    std::set<std::pair<ObjectIndex, ObjectIndex>> out_of_reach;
  };
  std::vector<Roles> roles;  // per task set
};

namespace {

model::TypeId paramType(const model::Domain& d, PredicateId p, std::size_t i) {
  return p == kNone ? kNone : d.predicates[p].params.at(i).type.object_type;
}

bool ofType(const model::Domain& d, const model::TaskSet& set, ObjectIndex o, model::TypeId t) {
  return t != kNone && d.isSubtype(set.objects[o].type, t);
}

}  // namespace

TabletopWorld::TabletopWorld(const model::Domain& domain, TabletopRules rules)
    : domain_(domain), rules_(std::move(rules)), vocabulary_(std::make_unique<Vocabulary>()) {
  Vocabulary& v = *vocabulary_;
  auto find = [&](const char* name) { return domain.findPredicate(name).value_or(kNone); };
  v.on = find("On");
  v.holding = find("Holding");
  v.hand_empty = find("HandEmpty");
  v.clear = find("Clear");
  v.is_open = find("IsOpen");
  v.is_closed = find("IsClosed");
  v.in = find("In");
  v.in_reach = find("InReach");
  for (const model::TaskSet& set : domain.task_sets) {
    Vocabulary::Roles r;
    const std::size_t n = set.objects.size();
    r.movable.assign(n, false);
    r.support.assign(n, false);
    r.arm.assign(n, false);
    r.container.assign(n, false);
    r.unlimited.assign(n, false);
    r.heavy.assign(n, false);
    for (ObjectIndex o = 0; o < n; ++o) {
      const std::string& name = domain.nameOf(set.objects[o].name);
      r.movable[o] = ofType(domain, set, o, paramType(domain, v.on, 0)) ||
                     ofType(domain, set, o, paramType(domain, v.holding, 1));
      r.support[o] = ofType(domain, set, o, paramType(domain, v.on, 1));
      r.arm[o] = ofType(domain, set, o, paramType(domain, v.holding, 0)) ||
                 ofType(domain, set, o, paramType(domain, v.hand_empty, 0));
      r.container[o] = ofType(domain, set, o, paramType(domain, v.in, 1)) ||
                       ofType(domain, set, o, paramType(domain, v.is_open, 0));
      r.heavy[o] = rules_.heavy.count(name) > 0;
      if (!rules_.unlimited.empty()) {
        r.unlimited[o] = rules_.unlimited.count(name) > 0;
      } else if (set.scene != kNone && set.objects[o].scene_body != kNone) {
        const model::SceneBody& body = domain.scenes[set.scene].bodies[set.objects[o].scene_body];
        r.unlimited[o] = body.role == model::BodyRole::Fixture &&
                         body.shape.kind == model::Shape::Kind::Box;
      }
      if (r.arm[o]) r.movable[o] = r.support[o] = false;
    }
    for (const auto& [arm, object] : rules_.out_of_reach) {
      auto a = set.findObject(domain.symbols.find(arm));
      auto x = set.findObject(domain.symbols.find(object));
      if (a && x) r.out_of_reach.insert({*a, *x});
    }
    v.roles.push_back(std::move(r));
  }
}

TabletopWorld::~TabletopWorld() = default;

bool TabletopWorld::senses(PredicateId p) const {
  const Vocabulary& v = *vocabulary_;
  return p != kNone && (p == v.on || p == v.holding || p == v.hand_empty || p == v.clear ||
                        p == v.is_open || p == v.is_closed || p == v.in || p == v.in_reach);
}

using Arrangement = TabletopWorld::Arrangement;

// ---------------------------------------------------------------------------------------------
// The encoder/decoder and the policies need the vocabulary and the task set's roles together.
class TabletopModel {
 public:
  using Roles = TabletopWorld::Vocabulary;

  TabletopModel(const model::Domain& d, const model::TaskSet& set,
                const TabletopWorld::Vocabulary& v, std::size_t set_index)
      : d_(d), set_(set), v_(v), r_(v.roles[set_index]) {}

  std::size_t size() const { return set_.objects.size(); }

  std::vector<ObjectIndex> onTop(const Arrangement& w, ObjectIndex s) const {
    std::vector<ObjectIndex> out;
    for (ObjectIndex x = 0; x < size(); ++x)
      if (w.place[x].kind == Place::Kind::On && w.place[x].where == s) out.push_back(x);
    return out;
  }
  std::vector<ObjectIndex> heldBy(const Arrangement& w, ObjectIndex arm) const {
    std::vector<ObjectIndex> out;
    for (ObjectIndex x = 0; x < size(); ++x)
      if (w.place[x].kind == Place::Kind::Held &&
          std::count(w.place[x].holders.begin(), w.place[x].holders.end(), arm))
        out.push_back(x);
    return out;
  }
  bool clear(const Arrangement& w, ObjectIndex s) const { return onTop(w, s).empty(); }
  bool handEmpty(const Arrangement& w, ObjectIndex arm) const { return heldBy(w, arm).empty(); }
  bool inReach(ObjectIndex arm, ObjectIndex x) const {
    return r_.out_of_reach.count({arm, x}) == 0;
  }
  bool isArm(ObjectIndex o) const { return r_.arm[o]; }
  bool isMovable(ObjectIndex o) const { return r_.movable[o]; }
  bool isSupport(ObjectIndex o) const { return r_.support[o]; }
  bool isContainer(ObjectIndex o) const { return r_.container[o]; }
  bool isHeavy(ObjectIndex o) const { return r_.heavy[o]; }
  bool hasRoom(const Arrangement& w, ObjectIndex s) const { return r_.unlimited[s] || clear(w, s); }
  // Whether putting x on s would make x (indirectly) support itself.
  bool wouldCycle(const Arrangement& w, ObjectIndex x, ObjectIndex s) const {
    for (ObjectIndex at = s; at != kNone;) {
      if (at == x) return true;
      const Place& p = w.place[at];
      at = (p.kind == Place::Kind::On || p.kind == Place::Kind::In) ? p.where : kNone;
    }
    return false;
  }

  State encode(const Arrangement& w) const {
    std::vector<Atom> atoms;
    auto add = [&](PredicateId p, std::vector<ObjectIndex> args) {
      if (p != kNone && fits(p, args)) atoms.push_back(Atom{p, std::move(args)});
    };
    for (ObjectIndex x = 0; x < size(); ++x) {
      const Place& p = w.place[x];
      if (p.kind == Place::Kind::On) add(v_.on, {x, p.where});
      if (p.kind == Place::Kind::In) add(v_.in, {x, p.where});
      if (p.kind == Place::Kind::Held)
        for (ObjectIndex arm : p.holders) add(v_.holding, {arm, x});
      if (isArm(x) && handEmpty(w, x)) add(v_.hand_empty, {x});
      if (isSupport(x) && clear(w, x)) add(v_.clear, {x});
      if (isContainer(x)) {
        if (w.open[x]) add(v_.is_open, {x});
        else add(v_.is_closed, {x});
      }
    }
    if (v_.in_reach != kNone)
      for (ObjectIndex arm = 0; arm < size(); ++arm)
        if (isArm(arm))
          for (ObjectIndex x = 0; x < size(); ++x)
            if (!isArm(x) && inReach(arm, x)) add(v_.in_reach, {arm, x});
    return State(std::move(atoms));
  }

  // The arrangement a state describes; nullopt when the state is not one (an object in two
  // places, a movable object nowhere).
  std::optional<Arrangement> decode(const State& s) const {
    Arrangement w = empty();
    for (const Atom& a : s.atoms()) {
      if (a.predicate == v_.on || a.predicate == v_.in) {
        ObjectIndex x = a.args[0];
        if (w.place[x].kind != Place::Kind::None) return std::nullopt;
        w.place[x].kind = a.predicate == v_.on ? Place::Kind::On : Place::Kind::In;
        w.place[x].where = a.args[1];
      } else if (a.predicate == v_.holding) {
        ObjectIndex x = a.args[1];
        if (w.place[x].kind != Place::Kind::None && w.place[x].kind != Place::Kind::Held)
          return std::nullopt;
        w.place[x].kind = Place::Kind::Held;
        w.place[x].holders.push_back(a.args[0]);
      } else if (a.predicate == v_.is_open) {
        w.open[a.args[0]] = true;
      }
    }
    for (ObjectIndex x = 0; x < size(); ++x)
      if (isMovable(x) && w.place[x].kind == Place::Kind::None) return std::nullopt;
    return w;
  }

  Arrangement empty() const {
    Arrangement w;
    w.place.assign(size(), Place{});
    w.open.assign(size(), false);
    return w;
  }

 private:
  bool fits(PredicateId p, const std::vector<ObjectIndex>& args) const {
    const model::Predicate& pred = d_.predicates[p];
    for (std::size_t i = 0; i < args.size(); ++i)
      if (!d_.isSubtype(set_.objects[args[i]].type, pred.params[i].type.object_type)) return false;
    return true;
  }

  const model::Domain& d_;
  const model::TaskSet& set_;
  const TabletopWorld::Vocabulary& v_;
  const TabletopWorld::Vocabulary::Roles& r_;
};

namespace {

template <typename T>
const T& pick(const std::vector<T>& options, std::mt19937_64& rng) {
  return options[std::uniform_int_distribution<std::size_t>(0, options.size() - 1)(rng)];
}

// Places every movable object that `w` leaves nowhere, at random, respecting room and cycles.
bool randomizeRest(const TabletopModel& m, Arrangement& w, std::mt19937_64& rng) {
  std::vector<ObjectIndex> order;
  for (ObjectIndex x = 0; x < m.size(); ++x)
    if (m.isMovable(x) && w.place[x].kind == Place::Kind::None) order.push_back(x);
  std::shuffle(order.begin(), order.end(), rng);
  for (ObjectIndex x : order) {
    std::vector<Place> options;
    for (ObjectIndex s = 0; s < m.size(); ++s) {
      if (s == x || !m.isSupport(s) || m.wouldCycle(w, x, s)) continue;
      if (w.place[s].kind == Place::Kind::Held) continue;  // nothing rests on a held object
      if (!m.hasRoom(w, s)) continue;
      options.push_back(Place{Place::Kind::On, s, {}});
      if (m.isContainer(s)) options.push_back(Place{Place::Kind::In, s, {}});
    }
    for (ObjectIndex arm = 0; arm < m.size(); ++arm)
      if (m.isArm(arm) && m.handEmpty(w, arm) && m.clear(w, x) && std::uniform_int_distribution<int>(0, 3)(rng) == 0)
        options.push_back(Place{Place::Kind::Held, kNone, {arm}});
    if (options.empty()) return false;
    w.place[x] = pick(options, rng);
  }
  // A second free hand sometimes holds an object already held (a dual-arm grasp).
  for (ObjectIndex x = 0; x < m.size(); ++x) {
    if (w.place[x].kind != Place::Kind::Held) continue;
    for (ObjectIndex arm = 0; arm < m.size(); ++arm)
      if (m.isArm(arm) && m.handEmpty(w, arm) && std::uniform_int_distribution<int>(0, 2)(rng) == 0) {
        w.place[x].holders.push_back(arm);
        std::sort(w.place[x].holders.begin(), w.place[x].holders.end());
      }
  }
  for (ObjectIndex c = 0; c < m.size(); ++c)
    if (m.isContainer(c) && std::uniform_int_distribution<int>(0, 1)(rng)) w.open[c] = !w.open[c];
  return true;
}

}  // namespace

std::optional<State> TabletopWorld::realize(const TrialRequest& request, std::mt19937_64& rng,
                                            std::string& problem) const {
  const model::TaskSet& set = domain_.task_sets.at(request.task_set);
  TabletopModel m(domain_, set, *vocabulary_, request.task_set);
  const Vocabulary& v = *vocabulary_;
  std::vector<model::GroundLiteral> sensed;
  for (const model::GroundLiteral& lit : request.start)
    if (senses(lit.predicate)) sensed.push_back(lit);

  if (!request.randomize_others) {
    std::vector<Atom> positives;
    for (const model::GroundLiteral& lit : sensed)
      if (!lit.negated) positives.push_back(toAtom(lit));
    State wanted(std::move(positives));
    std::optional<Arrangement> w = m.decode(wanted);
    if (!w) {
      problem = "the state puts an object in two places or leaves one nowhere";
      return std::nullopt;
    }
    State got = m.encode(*w);
    auto closed = [&](model::PredicateId p) {
      return std::find(request.closed.begin(), request.closed.end(), p) != request.closed.end();
    };
    if (got.filtered(closed) != wanted.filtered(closed) || !got.satisfies(sensed)) {
      problem = "not a physical arrangement: it would sense as " +
                stateText(domain_, set, got);
      return std::nullopt;
    }
    return got;
  }

  // Rejection sampling: the literals that fix a place first, the rest at random.
  for (int attempt = 0; attempt < 400; ++attempt) {
    Arrangement w = m.empty();
    bool ok = true;
    for (const model::GroundLiteral& lit : sensed) {
      if (lit.negated) continue;
      ObjectIndex x = kNone;
      Place place;
      if (lit.predicate == v.on) { x = lit.args[0]; place = {Place::Kind::On, lit.args[1], {}}; }
      if (lit.predicate == v.in) { x = lit.args[0]; place = {Place::Kind::In, lit.args[1], {}}; }
      if (lit.predicate == v.holding) {
        x = lit.args[1];
        place = {Place::Kind::Held, kNone, {lit.args[0]}};
        if (w.place[x].kind == Place::Kind::Held) {
          place.holders = w.place[x].holders;
          place.holders.push_back(lit.args[0]);
          std::sort(place.holders.begin(), place.holders.end());
        }
      }
      if (lit.predicate == v.is_open) w.open[lit.args[0]] = true;
      if (x == kNone) continue;
      if (w.place[x].kind != Place::Kind::None && w.place[x].kind != place.kind) ok = false;
      w.place[x] = place;
    }
    if (!ok) break;
    if (!randomizeRest(m, w, rng)) continue;
    for (const model::GroundLiteral& lit : sensed) {  // literals about open/closed decide it
      if (lit.predicate == v.is_open) w.open[lit.args[0]] = !lit.negated;
      if (lit.predicate == v.is_closed) w.open[lit.args[0]] = lit.negated;
    }
    State s = m.encode(w);
    if (s.satisfies(sensed)) return s;
  }
  problem = "no arrangement satisfies the start literals";
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------
// Policies: hidden true effects, by template name. Arguments are the template's, in order.

namespace {

struct Run {
  const TabletopModel& m;
  Arrangement w;
  FakeOutcome out;

  bool fail(std::string why, double error = 0.05) {
    out.succeeded = false;
    out.failure_reason = std::move(why);
    out.error = error;
    return false;
  }
  bool grasp(ObjectIndex arm, ObjectIndex x) {
    if (!m.isArm(arm) || !m.isMovable(x)) return fail("close: nothing to grasp");
    if (!m.inReach(arm, x)) return fail("reach: no IK solution, the target is out of reach", 0.3);
    Place& p = w.place[x];
    if (p.kind == Place::Kind::Held) {
      if (std::count(p.holders.begin(), p.holders.end(), arm)) return true;
      if (!m.handEmpty(w, arm)) return fail("close: the hand already holds an object");
      p.holders.push_back(arm);  // a second hand on the same object
      std::sort(p.holders.begin(), p.holders.end());
      return true;
    }
    if (!m.handEmpty(w, arm)) return fail("close: the hand already holds an object");
    if (!m.clear(w, x)) return fail("close: the fingers hit an object on top", 0.03);
    if (p.kind == Place::Kind::In && !w.open[p.where])
      return fail("reach: the container is closed", 0.1);
    if (m.isHeavy(x)) {
      p = Place{Place::Kind::Held, kNone, {arm}};  // grasped, but it stays where it is
      return true;
    }
    p = Place{Place::Kind::Held, kNone, {arm}};
    return true;
  }
  // The object held by `arm` goes onto s (or onto whatever occupies s).
  bool place(ObjectIndex arm, ObjectIndex x, ObjectIndex s, bool inside) {
    Place& p = w.place[x];
    if (p.kind != Place::Kind::Held || !std::count(p.holders.begin(), p.holders.end(), arm))
      return true;  // the arm moves and opens an empty hand: nothing changes
    if (!m.inReach(arm, s)) return fail("reach: no IK solution, the target is out of reach", 0.3);
    if (m.isHeavy(x) && p.holders.size() < 2)
      return fail("reach: the joint torques saturate, the object is too heavy for one arm", 0.2);
    if (s == x || m.wouldCycle(w, x, s)) return fail("reach: cannot place an object on itself");
    if (inside && m.isContainer(s) && w.open[s]) {
      p = Place{Place::Kind::In, s, {}};
      return true;
    }
    // On the top of s, or on whatever sits there already.
    ObjectIndex target = s;
    while (!m.hasRoom(w, target)) {
      std::vector<ObjectIndex> top = m.onTop(w, target);
      target = top.front();
    }
    p = Place{Place::Kind::On, target, {}};
    return true;
  }
  bool setOpen(ObjectIndex arm, ObjectIndex c, bool open) {
    if (!m.isContainer(c)) return fail("pull: no handle");
    if (!m.handEmpty(w, arm)) return fail("reach: the hand is full, it cannot take the handle");
    if (!m.inReach(arm, c)) return fail("reach: no IK solution, the target is out of reach", 0.3);
    w.open[c] = open;
    return true;
  }
};

double hyperError(const TabletopRules& rules, const model::Domain& d, const TrialRequest& r) {
  if (r.policy == kNone) return 0;
  const model::PolicyTemplate& policy = d.policies[r.policy];
  double error = 0;
  for (const TabletopRules::GoodRange& g : rules.good_ranges) {
    if (d.nameOf(policy.name) != g.policy) continue;
    for (std::size_t i = 0; i < policy.hyperparams.size(); ++i) {
      if (d.nameOf(policy.hyperparams[i].name) != g.param) continue;
      double value = i < r.hyperparameters.size() ? r.hyperparameters[i]
                                                   : policy.hyperparams[i].default_value;
      error += std::max({0.0, g.lo - value, value - g.hi});
    }
  }
  return error;
}

}  // namespace

FakeOutcome TabletopWorld::execute(const TrialRequest& request, const State& start,
                                   std::mt19937_64& rng) const {
  const model::TaskSet& set = domain_.task_sets.at(request.task_set);
  TabletopModel m(domain_, set, *vocabulary_, request.task_set);
  std::optional<Arrangement> decoded = m.decode(start);
  Run run{m, decoded ? *decoded : m.empty(), {}};
  run.out.end = start;
  const std::string& name = domain_.nameOf(domain_.policies.at(request.policy).name);
  const std::vector<ObjectIndex>& a = request.objects;
  auto arg = [&](std::size_t i) { return i < a.size() ? a[i] : kNone; };

  double miss = hyperError(rules_, domain_, request);
  if (miss > 0) {
    run.fail("reach: the hand missed the target by " + std::to_string(miss) + " m", miss);
    return run.out;
  }
  if (rules_.noise > 0 && std::uniform_real_distribution<double>(0, 1)(rng) < rules_.noise) {
    run.fail("close: the grasp slipped");
    return run.out;
  }

  bool ok = true;
  if (name == "top_grasp" || name == "side_grasp" || name == "grasp") {
    ok = run.grasp(arg(0), arg(1));
  } else if (name == "place_on") {
    ok = run.place(arg(0), arg(1), arg(2), false);
  } else if (name == "put_in") {
    ok = run.place(arg(0), arg(1), arg(2), true);
  } else if (name == "pick_and_place") {
    ok = run.grasp(arg(0), arg(1)) && run.place(arg(0), arg(1), arg(2), false);
  } else if (name == "open_container") {
    ok = run.setOpen(arg(0), arg(1), true);
  } else if (name == "close_container") {
    ok = run.setOpen(arg(0), arg(1), false);
  } else if (name == "carry_together") {  // (r1, r2, x, s): both arms carry x onto s
    Place& p = run.w.place[arg(2)];
    bool both = p.kind == Place::Kind::Held &&
                std::count(p.holders.begin(), p.holders.end(), arg(0)) &&
                std::count(p.holders.begin(), p.holders.end(), arg(1));
    if (p.kind == Place::Kind::Held && !both && m.isHeavy(arg(2)))
      ok = run.fail("reach: the joint torques saturate, the object is too heavy for one arm", 0.2);
    else if (both)
      p = Place{Place::Kind::On, arg(3), {}};
  } else {
    ok = run.fail("no such policy in the fake world: " + name);
  }
  if (ok) run.out.end = m.encode(run.w);
  return run.out;
}

}  // namespace btgc::ground::testing
