#include "compiler/ground/testing/tabletop_world.h"

#include <algorithm>

#include "compiler/ground/testing/tabletop_model.h"

namespace btgc::ground::testing {

using model::kNone;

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
  v.in = find("In");
  v.in_reach = find("InReach");
  v.is_open = find("IsOpen");
  v.is_closed = find("IsClosed");
  v.switched_on = find("IsSwitchedOn");
  v.switched_off = find("IsSwitchedOff");
  v.full = find("IsFull");
  v.half = find("IsHalfFull");
  v.empty = find("IsEmpty");
  v.mobile = domain.findPolicy("navigate_to").has_value();
  std::optional<model::TypeId> bin = domain.findType("bin");
  for (const model::TaskSet& set : domain.task_sets) {
    Vocabulary::Roles r;
    const std::size_t n = set.objects.size();
    for (auto* role : {&r.movable, &r.support, &r.arm, &r.door, &r.switchable, &r.vessel, &r.bin,
                       &r.unlimited, &r.heavy})
      role->assign(n, false);
    r.default_reach.assign(n, {});
    for (ObjectIndex o = 0; o < n; ++o) {
      auto is = [&](PredicateId p, std::size_t i) { return ofType(domain, set, o, paramType(domain, p, i)); };
      r.arm[o] = is(v.holding, 0) || is(v.hand_empty, 0);
      if (r.arm[o]) continue;
      r.movable[o] = is(v.on, 0) || is(v.holding, 1);
      r.support[o] = is(v.on, 1) || is(v.in, 1);
      r.door[o] = is(v.is_open, 0) || is(v.is_closed, 0);
      r.switchable[o] = is(v.switched_on, 0) || is(v.switched_off, 0);
      r.vessel[o] = is(v.full, 0) || is(v.half, 0) || is(v.empty, 0);
      r.bin[o] = bin && domain.isSubtype(set.objects[o].type, *bin);
      const std::string& name = domain.nameOf(set.objects[o].name);
      const model::SceneBody* body = nullptr;
      if (set.scene != kNone && set.objects[o].scene_body != kNone)
        body = &domain.scenes[set.scene].bodies[set.objects[o].scene_body];
      // As in the simulation, a fixture of a scene has a switch only with a button (a keypoint
      // of the scene, or a link of its URDF, which this world does not read: then the task set
      // must speak of its switch).
      if (body && r.switchable[o]) {
        bool button = false;
        for (const auto& [key, offset] : body->keypoints) button = button || domain.nameOf(key) == "button";
        auto mentioned = [&](const std::vector<model::GroundLiteral>& literals) {
          for (const model::GroundLiteral& l : literals)
            if ((l.predicate == v.switched_on || l.predicate == v.switched_off) && l.args[0] == o)
              return true;
          return false;
        };
        bool spoken = mentioned(set.init);
        for (const model::Task& t : set.tasks) spoken = spoken || mentioned(t.goal);
        r.switchable[o] = button || (body->shape.kind == model::Shape::Kind::Urdf && spoken);
      }
      if (!rules_.unlimited.empty()) r.unlimited[o] = rules_.unlimited.count(name) > 0;
      else if (body) r.unlimited[o] = body->role == model::BodyRole::Fixture &&  // a table, a
                                      body->shape.kind != model::Shape::Kind::Region;  // cabinet
      else r.unlimited[o] = !r.movable[o];
      if (!rules_.heavy.empty()) r.heavy[o] = rules_.heavy.count(name) > 0;
      else r.heavy[o] = r.bin[o] || (body && body->mass > 3.0);
    }
    // What each arm reaches: the fixtures the task set's init says it reaches, else all of them.
    for (ObjectIndex a = 0; a < n; ++a) {
      if (!r.arm[a]) continue;
      for (const model::GroundLiteral& l : set.init)
        if (l.predicate == v.in_reach && !l.negated && l.args[0] == a && !r.movable[l.args[1]])
          r.default_reach[a].insert(l.args[1]);
      if (r.default_reach[a].empty())
        for (ObjectIndex o = 0; o < n; ++o)
          if (!r.arm[o] && !r.movable[o]) r.default_reach[a].insert(o);
    }
    // An init that says which movable objects an arm reaches leaves the others out of its reach.
    for (ObjectIndex a = 0; a < n; ++a) {
      if (!r.arm[a]) continue;
      std::set<ObjectIndex> listed;
      for (const model::GroundLiteral& l : set.init)
        if (l.predicate == v.in_reach && !l.negated && l.args[0] == a && r.movable[l.args[1]])
          listed.insert(l.args[1]);
      if (listed.empty()) continue;
      for (ObjectIndex o = 0; o < n; ++o)
        if (r.movable[o] && !listed.count(o)) r.out_of_reach.insert({a, o});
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
  for (PredicateId q : {v.on, v.holding, v.hand_empty, v.clear, v.in, v.in_reach, v.is_open,
                        v.is_closed, v.switched_on, v.switched_off, v.full, v.half, v.empty})
    if (q != kNone && q == p) return true;
  return false;
}

// ---------------------------------------------------------------------------------------------
// TabletopModel

std::vector<ObjectIndex> TabletopModel::onTop(const Arrangement& w, ObjectIndex s) const {
  std::vector<ObjectIndex> out;
  for (ObjectIndex x = 0; x < size(); ++x)
    if (w.place[x].kind == Place::Kind::On && w.place[x].where == s) out.push_back(x);
  return out;
}

bool TabletopModel::holds(const Arrangement& w, ObjectIndex arm, ObjectIndex x) const {
  const Place& p = w.place[x];
  return std::count(p.holders.begin(), p.holders.end(), arm) > 0;
}

bool TabletopModel::handEmpty(const Arrangement& w, ObjectIndex arm) const {
  for (ObjectIndex x = 0; x < size(); ++x)
    if (holds(w, arm, x)) return false;
  return true;
}

bool TabletopModel::wouldCycle(const Arrangement& w, ObjectIndex x, ObjectIndex s) const {
  for (ObjectIndex at = s, guard = 0; at != kNone && guard <= size(); ++guard) {
    if (at == x) return true;
    const Place& p = w.place[at];
    at = (p.kind == Place::Kind::On || p.kind == Place::Kind::In) ? p.where : kNone;
  }
  return false;
}

bool TabletopModel::reaches(const Arrangement& w, ObjectIndex arm, ObjectIndex o) const {
  if (r_.out_of_reach.count({arm, o})) return false;
  for (std::size_t guard = 0; guard <= size(); ++guard) {
    const Place& p = w.place[o];
    if (p.kind == Place::Kind::Held) return holds(w, arm, o);
    if (p.kind == Place::Kind::None) return w.reach[arm].count(o) > 0;
    o = p.where;
    if (r_.out_of_reach.count({arm, o})) return false;
  }
  return false;
}

Arrangement TabletopModel::empty() const {
  Arrangement w;
  w.place.assign(size(), Place{});
  w.open.assign(size(), false);
  w.on.assign(size(), false);
  w.level.assign(size(), 0);
  w.reach = r_.default_reach;
  return w;
}

bool TabletopModel::fits(PredicateId p, const std::vector<ObjectIndex>& args) const {
  const model::Predicate& pred = d_.predicates[p];
  for (std::size_t i = 0; i < args.size(); ++i)
    if (!d_.isSubtype(set_.objects[args[i]].type, pred.params[i].type.object_type)) return false;
  return true;
}

State TabletopModel::encode(const Arrangement& w) const {
  std::vector<Atom> atoms;
  auto add = [&](PredicateId p, std::vector<ObjectIndex> args) {
    if (p != kNone && fits(p, args)) atoms.push_back(Atom{p, std::move(args)});
  };
  for (ObjectIndex x = 0; x < size(); ++x) {
    const Place& p = w.place[x];
    // As the physics senses it: an object a hand grips where it stands rests on nothing, and
    // leaves its support clear (runtime/sense: resting_on and nothing_on skip held objects).
    if (p.kind == Place::Kind::On && p.holders.empty()) add(v_.on, {x, p.where});
    if (p.kind == Place::Kind::In && p.holders.empty()) add(v_.in, {x, p.where});
    for (ObjectIndex arm : p.holders) add(v_.holding, {arm, x});
    if (isArm(x)) {
      if (handEmpty(w, x)) add(v_.hand_empty, {x});
      if (v_.in_reach != kNone)
        for (ObjectIndex o = 0; o < size(); ++o)
          if (!isArm(o) && reaches(w, x, o)) add(v_.in_reach, {x, o});
      continue;
    }
    const std::vector<ObjectIndex> on = onTop(w, x);
    if (isSupport(x) && std::all_of(on.begin(), on.end(),
                                    [&](ObjectIndex y) { return !w.place[y].holders.empty(); }))
      add(v_.clear, {x});
    if (hasDoor(x)) add(w.open[x] ? v_.is_open : v_.is_closed, {x});
    if (isSwitchable(x)) add(w.on[x] ? v_.switched_on : v_.switched_off, {x});
    if (isVessel(x)) add(w.level[x] == 2 ? v_.full : w.level[x] == 1 ? v_.half : v_.empty, {x});
  }
  return State(std::move(atoms));
}

std::optional<Arrangement> TabletopModel::decode(const State& s) const {
  Arrangement w = empty();
  std::vector<bool> level_known(size(), false);
  std::vector<std::set<ObjectIndex>> reach(size());
  for (const Atom& a : s.atoms()) {
    const PredicateId p = a.predicate;
    if (p == v_.on || p == v_.in) {
      ObjectIndex x = a.args[0];
      if (w.place[x].kind != Place::Kind::None) return std::nullopt;
      w.place[x] = Place{p == v_.on ? Place::Kind::On : Place::Kind::In, a.args[1], {}};
    } else if (p == v_.holding) {
      ObjectIndex x = a.args[1];
      if (w.place[x].kind != Place::Kind::None && w.place[x].kind != Place::Kind::Held)
        return std::nullopt;
      w.place[x].kind = Place::Kind::Held;
      w.place[x].holders.push_back(a.args[0]);
      std::sort(w.place[x].holders.begin(), w.place[x].holders.end());
    } else if (p == v_.is_open) {
      w.open[a.args[0]] = true;
    } else if (p == v_.switched_on) {
      w.on[a.args[0]] = true;
    } else if (p == v_.full || p == v_.half || p == v_.empty) {
      w.level[a.args[0]] = p == v_.full ? 2 : p == v_.half ? 1 : 0;
      level_known[a.args[0]] = true;
    } else if (p == v_.in_reach && !isMovable(a.args[1])) {
      reach[a.args[0]].insert(a.args[1]);
    }
  }
  for (ObjectIndex x = 0; x < size(); ++x) {
    if (isMovable(x) && w.place[x].kind == Place::Kind::None) return std::nullopt;
    if (isVessel(x) && !level_known[x]) return std::nullopt;
    // Only a mobile base goes elsewhere; a fixed arm reaches what it always reaches.
    if (isArm(x) && isMobile() && v_.in_reach != kNone) w.reach[x] = reach[x];
  }
  return w;
}

// ---------------------------------------------------------------------------------------------
// Set-up

namespace {

template <typename T>
const T& pick(const std::vector<T>& options, std::mt19937_64& rng) {
  return options[std::uniform_int_distribution<std::size_t>(0, options.size() - 1)(rng)];
}

bool coin(std::mt19937_64& rng, int one_in) {
  return std::uniform_int_distribution<int>(0, one_in - 1)(rng) == 0;
}

// Places every movable object `w` leaves nowhere at random, and draws the other state at random
// where `fixed` does not decide it.
bool randomizeRest(const TabletopModel& m, Arrangement& w, const std::vector<bool>& fixed_switch,
                   std::mt19937_64& rng) {
  std::vector<ObjectIndex> order;
  for (ObjectIndex x = 0; x < m.size(); ++x)
    if (m.isMovable(x) && w.place[x].kind == Place::Kind::None) order.push_back(x);
  std::shuffle(order.begin(), order.end(), rng);
  for (ObjectIndex x : order) {
    std::vector<Place> options;
    for (ObjectIndex s = 0; s < m.size(); ++s) {
      if (s == x || !m.isSupport(s) || m.wouldCycle(w, x, s)) continue;
      if (w.place[s].kind == Place::Kind::Held) continue;  // nothing rests on a held object
      if (m.isReceptacle(s)) options.push_back(Place{Place::Kind::In, s, {}});
      if (m.hasRoom(w, s)) options.push_back(Place{Place::Kind::On, s, {}});
    }
    for (ObjectIndex arm = 0; arm < m.size(); ++arm)
      if (m.isArm(arm) && m.handEmpty(w, arm) && m.clear(w, x) && coin(rng, 4))
        options.push_back(Place{Place::Kind::Held, model::kNone, {arm}});
    if (options.empty()) return false;
    w.place[x] = pick(options, rng);
  }
  // A second free hand sometimes holds a heavy object already held (a dual-arm grasp).
  for (ObjectIndex x = 0; x < m.size(); ++x) {
    if (w.place[x].kind != Place::Kind::Held || !m.isHeavy(x)) continue;
    for (ObjectIndex arm = 0; arm < m.size(); ++arm)
      if (m.isArm(arm) && m.handEmpty(w, arm) && coin(rng, 3)) {
        w.place[x].holders.push_back(arm);
        std::sort(w.place[x].holders.begin(), w.place[x].holders.end());
      }
  }
  std::vector<ObjectIndex> fixtures;
  for (ObjectIndex o = 0; o < m.size(); ++o)
    if (!m.isArm(o) && !m.isMovable(o)) fixtures.push_back(o);
  for (ObjectIndex o = 0; o < m.size(); ++o) {
    if (fixed_switch[o]) continue;
    if (m.hasDoor(o)) w.open[o] = coin(rng, 2);
    if (m.isSwitchable(o)) w.on[o] = coin(rng, 2);
    if (m.isVessel(o)) w.level[o] = std::uniform_int_distribution<int>(0, 2)(rng);
    if (m.isArm(o) && m.isMobile() && !fixtures.empty()) w.reach[o] = {pick(fixtures, rng)};
  }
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
    auto closed = [&](PredicateId p) {
      return std::find(request.closed.begin(), request.closed.end(), p) != request.closed.end();
    };
    if (got.filtered(closed) != wanted.filtered(closed) || !got.satisfies(sensed)) {
      problem = "not a physical arrangement: it would sense as " + stateText(domain_, set, got);
      return std::nullopt;
    }
    return got;
  }

  // Rejection sampling: the literals that fix something first, the rest at random.
  for (int attempt = 0; attempt < 400; ++attempt) {
    Arrangement w = m.empty();
    std::vector<bool> fixed(m.size(), false);
    bool ok = true;
    for (const model::GroundLiteral& lit : sensed) {
      const PredicateId p = lit.predicate;
      const ObjectIndex o = lit.args.empty() ? model::kNone : lit.args[0];
      if (p == v.is_open || p == v.is_closed) {
        w.open[o] = (p == v.is_open) != lit.negated;
        fixed[o] = true;
      } else if (p == v.switched_on || p == v.switched_off) {
        w.on[o] = (p == v.switched_on) != lit.negated;
        fixed[o] = true;
      } else if ((p == v.full || p == v.half || p == v.empty) && !lit.negated) {
        w.level[o] = p == v.full ? 2 : p == v.half ? 1 : 0;
        fixed[o] = true;
      } else if (p == v.in_reach && !lit.negated && m.isMobile() && !m.isMovable(lit.args[1])) {
        if (!fixed[o]) w.reach[o].clear();
        w.reach[o].insert(lit.args[1]);
        fixed[o] = true;
      }
      if (lit.negated) continue;
      ObjectIndex x = model::kNone;
      Place place;
      if (p == v.on) { x = lit.args[0]; place = {Place::Kind::On, lit.args[1], {}}; }
      if (p == v.in) { x = lit.args[0]; place = {Place::Kind::In, lit.args[1], {}}; }
      if (p == v.holding) {
        x = lit.args[1];
        place = {Place::Kind::Held, model::kNone, {lit.args[0]}};
        if (w.place[x].kind == Place::Kind::Held) {
          place.holders = w.place[x].holders;
          place.holders.push_back(lit.args[0]);
          std::sort(place.holders.begin(), place.holders.end());
        }
      }
      if (x == model::kNone) continue;
      if (w.place[x].kind != Place::Kind::None && w.place[x].kind != place.kind) ok = false;
      w.place[x] = place;
    }
    if (!ok) break;
    if (!randomizeRest(m, w, fixed, rng)) continue;
    State s = m.encode(w);
    if (s.satisfies(sensed)) return s;
  }
  problem = "no arrangement satisfies the start literals";
  return std::nullopt;
}

}  // namespace btgc::ground::testing
