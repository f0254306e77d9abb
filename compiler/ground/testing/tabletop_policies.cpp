// What the symbolic household's policy templates really do, by template name. Arguments are the
// template's object parameters, in order.
#include <algorithm>

#include "compiler/ground/testing/tabletop_model.h"

namespace btgc::ground::testing {

using model::kNone;

namespace {

struct Run {
  const TabletopModel& m;
  Arrangement w;
  FakeOutcome out;
  bool grasp_opens_first = false;
  bool places_what_is_held = false;

  bool fail(std::string why, double error = 0.05) {
    out.succeeded = false;
    out.failure_reason = std::move(why);
    out.error = error;
    return false;
  }
  bool outOfReach() { return fail("reach: no IK solution, the target is out of reach", 0.3); }

  bool grasp(ObjectIndex arm, ObjectIndex x) {
    if (!m.isArm(arm) || !m.isMovable(x)) return fail("close: nothing to grasp");
    if (!m.reaches(w, arm, x)) return outOfReach();
    if (grasp_opens_first && !m.handEmpty(w, arm) && !m.holds(w, arm, x)) letGo(arm);
    Place& p = w.place[x];
    if (!p.holders.empty()) {
      if (m.holds(w, arm, x)) return true;
      if (!m.handEmpty(w, arm)) return fail("close: the hand already holds an object");
      p.holders.push_back(arm);  // a second hand on the same object
      std::sort(p.holders.begin(), p.holders.end());
      return true;
    }
    if (!m.handEmpty(w, arm)) return fail("close: the hand already holds an object");
    if (!m.clear(w, x)) return fail("close: the fingers hit an object on top", 0.03);
    if (p.kind == Place::Kind::In && m.hasDoor(p.where) && !w.open[p.where])
      return fail("reach: the door is closed", 0.1);
    p = Place{Place::Kind::Held, kNone, {arm}};
    return true;
  }
  // end_grip: the hand grips x where it stands (a second hand on it, or the first of two).
  bool gripWhereItStands(ObjectIndex arm, ObjectIndex x) {
    if (!m.isArm(arm) || !m.isMovable(x)) return fail("grip_end: nothing to grip");
    if (!m.reaches(w, arm, x)) return outOfReach();
    if (m.holds(w, arm, x)) return true;
    if (!m.handEmpty(w, arm)) return fail("close: the hand already holds an object");
    Place& p = w.place[x];
    if (p.kind == Place::Kind::In && m.hasDoor(p.where) && !w.open[p.where])
      return fail("reach: the door is closed", 0.1);
    p.holders.push_back(arm);
    std::sort(p.holders.begin(), p.holders.end());
    return true;
  }
  // Whatever `arm` holds alone falls to the floor; a second hand keeps what both hold.
  void letGo(ObjectIndex arm) {
    for (Place& p : w.place) {
      p.holders.erase(std::remove(p.holders.begin(), p.holders.end(), arm), p.holders.end());
      if (p.kind == Place::Kind::Held && p.holders.empty()) p = Place{};
    }
  }
  // The object `arm` holds goes onto (or into) s, or onto whatever occupies s.
  bool place(ObjectIndex arm, ObjectIndex x, ObjectIndex s, bool inside) {
    if (places_what_is_held && !m.holds(w, arm, x))
      for (ObjectIndex held = 0; held < w.place.size(); ++held)
        if (m.holds(w, arm, held)) x = held;
    Place& p = w.place[x];
    if (!m.holds(w, arm, x)) return true;  // the arm moves and opens an empty hand
    if (!m.reaches(w, arm, s)) return outOfReach();
    if (m.isHeavy(x) && p.holders.size() < 2)
      return fail("reach: the joint torques saturate, the object is too heavy for one arm", 0.2);
    if (s == x || m.wouldCycle(w, x, s)) return fail("reach: cannot place an object on itself");
    if (inside && m.isReceptacle(s) && (!m.hasDoor(s) || w.open[s])) {
      p = Place{Place::Kind::In, s, {}};
      return true;
    }
    ObjectIndex target = s;  // on the top of s, or on what sits there already (a closed lid)
    for (std::size_t guard = 0; !m.hasRoom(w, target) && guard < m.size(); ++guard)
      target = m.onTop(w, target).front();
    p = Place{Place::Kind::On, target, {}};
    return true;
  }
  bool door(ObjectIndex arm, ObjectIndex c, bool open) {
    if (!m.hasDoor(c)) return fail("reach: no handle to pull");
    if (!m.handEmpty(w, arm)) return fail("reach: the hand is full, it cannot take the handle");
    if (!m.reaches(w, arm, c)) return outOfReach();
    w.open[c] = open;
    if (open && m.isSwitchable(c)) w.on[c] = false;  // an appliance stops when its door opens
    return true;
  }
  bool press(ObjectIndex arm, ObjectIndex d) {
    if (!m.isSwitchable(d)) return fail("press: no button there");
    if (!m.handEmpty(w, arm)) return fail("press: the hand is full");
    if (!m.reaches(w, arm, d)) return outOfReach();
    if (m.hasDoor(d) && w.open[d] && !w.on[d]) return true;  // an open appliance does not start
    w.on[d] = !w.on[d];
    return true;
  }
  bool pour(ObjectIndex arm, ObjectIndex src, ObjectIndex dst) {
    if (!m.isVessel(src) || !m.isVessel(dst)) return fail("tilt: nothing to pour");
    if (!m.holds(w, arm, src)) return true;  // tilting an empty hand does nothing
    if (!m.reaches(w, arm, dst)) return outOfReach();
    if (w.level[src] == 0 || w.level[dst] == 2) return true;  // nothing flows
    --w.level[src];
    ++w.level[dst];
    return true;
  }
  bool drive(ObjectIndex arm, ObjectIndex s) {
    if (!m.isMobile()) return fail("navigate: the base does not move");
    if (m.isMovable(s)) return fail("navigate: no place to drive to");
    w.reach[arm] = {s};
    return true;
  }
  bool handover(ObjectIndex from, ObjectIndex to, ObjectIndex x) {
    if (!m.holds(w, from, x)) return fail("hand_over: the giving hand holds nothing");
    if (!m.handEmpty(w, to)) return fail("hand_over: the receiving hand is full");
    if (m.isHeavy(x)) return fail("hand_over: too heavy for one arm", 0.2);
    w.place[x].holders = {to};
    return true;
  }
  bool liftTogether(ObjectIndex a, ObjectIndex b, ObjectIndex x) {
    if (!m.handEmpty(w, a) || !m.handEmpty(w, b)) return fail("lift_together: a hand is full");
    if (!m.reaches(w, a, x) || !m.reaches(w, b, x)) return outOfReach();
    if (!m.clear(w, x)) return fail("lift_together: something is on top", 0.03);
    std::vector<ObjectIndex> hands{a, b};
    std::sort(hands.begin(), hands.end());
    w.place[x] = Place{Place::Kind::Held, kNone, hands};
    return true;
  }
  bool placeTogether(ObjectIndex a, ObjectIndex b, ObjectIndex x, ObjectIndex s) {
    if (!m.holds(w, a, x) || !m.holds(w, b, x)) {
      if (m.isHeavy(x) && (m.holds(w, a, x) || m.holds(w, b, x)))
        return fail("place_together: the joint torques saturate, one arm cannot carry it", 0.2);
      return true;
    }
    if (!m.reaches(w, a, s) || !m.reaches(w, b, s)) return outOfReach();
    if (s == x || m.wouldCycle(w, x, s)) return fail("place_together: cannot place an object on itself");
    ObjectIndex target = s;  // on the top of s, or on what sits there already
    for (std::size_t guard = 0; !m.hasRoom(w, target) && guard < m.size(); ++guard)
      target = m.onTop(w, target).front();
    w.place[x] = Place{Place::Kind::On, target, {}};
    return true;
  }
};

double hyperError(const TabletopRules& rules, const model::Domain& d, const TrialRequest& r) {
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
  run.grasp_opens_first = rules_.grasp_opens_first;
  run.places_what_is_held = rules_.places_what_is_held;
  const std::string& name = domain_.nameOf(domain_.policies.at(request.policy).name);
  const std::vector<ObjectIndex>& a = request.objects;
  auto arg = [&](std::size_t i) { return i < a.size() ? a[i] : kNone; };
  if (std::any_of(a.begin(), a.end(), [](ObjectIndex o) { return o == kNone; })) {
    run.fail("an argument is missing");
    return run.out;
  }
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
  if (name == "top_grasp" || name == "side_grasp" || name == "grasp") ok = run.grasp(arg(0), arg(1));
  else if (name == "place_on") ok = run.place(arg(0), arg(1), arg(2), false);
  else if (name == "put_in" || name == "put_inside") ok = run.place(arg(0), arg(1), arg(2), true);
  else if (name == "pick_and_place")
    ok = run.grasp(arg(0), arg(1)) && run.place(arg(0), arg(1), arg(2), false);
  else if (name == "open_container" || name == "open_door") ok = run.door(arg(0), arg(1), true);
  else if (name == "close_container" || name == "close_door") ok = run.door(arg(0), arg(1), false);
  else if (name == "press_switch") ok = run.press(arg(0), arg(1));
  else if (name == "pour_into") ok = run.pour(arg(0), arg(1), arg(2));
  else if (name == "navigate_to") ok = run.drive(arg(0), arg(1));
  else if (name == "handover") ok = run.handover(arg(0), arg(1), arg(2));
  else if (name == "end_grip") ok = run.gripWhereItStands(arg(0), arg(1));
  else if (name == "dual_lift") ok = run.liftTogether(arg(0), arg(1), arg(2));
  else if (name == "dual_place") ok = run.placeTogether(arg(0), arg(1), arg(2), arg(3));
  else if (name == "carry_together") {  // (r1, r2, x, s): both arms carry x onto s
    Place& p = run.w.place[arg(2)];
    bool both = m.holds(run.w, arg(0), arg(2)) && m.holds(run.w, arg(1), arg(2));
    if (p.kind == Place::Kind::Held && !both && m.isHeavy(arg(2)))
      ok = run.fail("reach: the joint torques saturate, the object is too heavy for one arm", 0.2);
    else if (both)
      p = Place{Place::Kind::On, arg(3), {}};
  } else {
    ok = run.fail("no such policy in the symbolic world: " + name);
  }
  if (ok) run.out.end = m.encode(run.w);
  if (rules_.doors_swing) {
    const model::PredicateId leaves = name.find("open") == 0 ? vocabulary_->is_closed : vocabulary_->is_open;
    const bool door = name == "open_container" || name == "open_door" || name == "close_container" ||
                      name == "close_door";
    for (const Atom& a : start.atoms())
      if (!run.out.end.holds(a))
        run.out.first_false.push_back({a, door && a.predicate == leaves ? 1.0 : 2.0});
    for (const Atom& a : run.out.end.atoms())
      if (!start.holds(a)) run.out.first_true.push_back({a, 2.0});
  }
  return run.out;
}

}  // namespace btgc::ground::testing
