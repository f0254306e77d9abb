#include "runtime/trial/sim_trial_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <set>

#include "runtime/arm/base_primitives.h"
#include "runtime/arm/dual_arm_primitives.h"
#include "runtime/arm/policy_runner.h"
#include "runtime/sense/realize.h"
#include "runtime/sense/sense.h"
#include "runtime/sim/world.h"

namespace btgc::trial {

using ground::Atom;
using ground::State;
using ground::TrialRequest;
using ground::TrialResult;
using model::GroundLiteral;
using model::ObjectIndex;
using model::PredicateId;
using sim::BodyIndex;

struct SimTrialRunner::Impl {
  const model::Domain& domain;
  SimTrialOptions options;
  std::map<std::uint32_t, sim::RobotModels> robots;  // per scene
  std::vector<bool> sensed;                          // per predicate
  // The predicates bound to the senses the arrangement is made of (kNone when absent).
  PredicateId resting_on = model::kNone, grasped = model::kNone, nothing_on = model::kNone,
              gripper_empty = model::kNone, in_reach = model::kNone;

  TrialResult run(const TrialRequest& request) const;
};

namespace {

const std::string& senseName(const model::Domain& d, PredicateId p) {
  static const std::string none;
  const model::Predicate& pred = d.predicates.at(p);
  return pred.sense ? d.nameOf(d.senses.at(pred.sense->sense).name) : none;
}

// Where each object goes, before anything moves: a support or a hand.
struct Arrangement {
  std::map<BodyIndex, BodyIndex> support;  // object -> the body it rests on
  std::map<BodyIndex, std::vector<BodyIndex>> hands;  // object -> the robots holding it
};

// m an object two hands hold is raised above where it stood: lift_together's default height.
constexpr double kCarriedTogetherLift = 0.10;

class Arranger {
 public:
  Arranger(const model::Domain& d, const model::TaskSet& set, sim::World& world,
           const SimTrialRunner::Impl& impl, std::mt19937_64& rng)
      : d_(d), set_(set), world_(world), impl_(impl), rng_(rng) {}

  BodyIndex body(ObjectIndex o) const {
    return o < set_.objects.size() ? set_.objects[o].scene_body : model::kNone;
  }

  // The support and grasp literals the request fixes.
  Arrangement fixed(const std::vector<GroundLiteral>& start, std::set<BodyIndex>& keep_clear,
                    std::set<BodyIndex>& keep_empty) const {
    Arrangement a;
    for (const GroundLiteral& l : start) {
      if (l.negated) continue;
      if (l.predicate == impl_.resting_on) a.support[body(l.args[0])] = body(l.args[1]);
      if (l.predicate == impl_.grasped) {
        std::vector<BodyIndex>& holders = a.hands[body(l.args[1])];
        if (std::find(holders.begin(), holders.end(), body(l.args[0])) == holders.end())
          holders.push_back(body(l.args[0]));
      }
      if (l.predicate == impl_.nothing_on) keep_clear.insert(body(l.args[0]));
      if (l.predicate == impl_.gripper_empty) keep_empty.insert(body(l.args[0]));
    }
    return a;
  }

  // Every free object somewhere at random: on a fixture, on a clear object, or in a free hand.
  void randomize(Arrangement& a, const std::set<BodyIndex>& keep_clear,
                 const std::set<BodyIndex>& keep_empty) {
    std::vector<BodyIndex> free;
    for (BodyIndex x : world_.bodies(model::BodyRole::Object))
      if (!a.support.count(x) && !a.hands.count(x)) free.push_back(x);
    std::shuffle(free.begin(), free.end(), rng_);
    for (BodyIndex x : free) {
      std::vector<std::pair<double, std::pair<int, BodyIndex>>> options;  // weight, (kind, body)
      for (BodyIndex f : world_.bodies(model::BodyRole::Fixture)) {
        if (keep_clear.count(f) || !fits(x, f)) continue;
        bool region = world_.shape(f).kind == model::Shape::Kind::Region;
        if (region && occupied(a, f)) continue;
        options.push_back({region ? 0.5 : 3.0, {0, f}});
      }
      for (BodyIndex y : world_.bodies(model::BodyRole::Object)) {
        if (y == x || keep_clear.count(y) || a.hands.count(y) || occupied(a, y) || !fits(x, y))
          continue;
        if (cycles(a, x, y)) continue;
        options.push_back({1.0, {0, y}});
      }
      for (BodyIndex r : world_.bodies(model::BodyRole::Robot)) {
        if (keep_empty.count(r) || holds(a, r) || occupied(a, x) || impl_.grasped == model::kNone)
          continue;
        options.push_back({0.6, {1, r}});
      }
      if (options.empty()) continue;
      std::vector<double> w;
      for (auto& o : options) w.push_back(o.first);
      auto choice = options[std::discrete_distribution<std::size_t>(w.begin(), w.end())(rng_)].second;
      if (choice.first == 0) a.support[x] = choice.second;
      else a.hands[x] = {choice.second};
    }
  }

  // Object states the arrangement does not decide — a vessel's level, a door, a switch, heat —
  // at random as well, so that a precondition on them (IsFull(src)) can show up: each atom of a
  // one-argument sensed predicate that `wanted` leaves open is made true with probability 1/2,
  // in random order (a later level of the same vessel overrides an earlier one). The wanted
  // literals are realized afterwards and win.
  void randomizeStates(const sense::PredicateSensor& sensor,
                       const std::vector<GroundLiteral>& wanted) {
    std::set<std::pair<PredicateId, ObjectIndex>> fixed;
    for (const GroundLiteral& l : wanted)
      if (l.args.size() == 1) fixed.insert({l.predicate, l.args[0]});
    std::vector<sense::SenseCall> calls;
    for (PredicateId p = 0; p < d_.predicates.size(); ++p) {
      if (d_.predicates[p].params.size() != 1 || p == impl_.nothing_on ||
          p == impl_.gripper_empty || p >= impl_.sensed.size() || !impl_.sensed[p])
        continue;
      for (ObjectIndex o = 0; o < set_.objects.size(); ++o) {
        if (fixed.count({p, o}) || body(o) == model::kNone) continue;
        if (!d_.isSubtype(set_.objects[o].type, d_.predicates[p].params[0].type.object_type))
          continue;
        std::optional<sense::SenseCall> call = sensor.call(p, {o});
        if (call && call->sense->realize) calls.push_back(*call);
      }
    }
    std::shuffle(calls.begin(), calls.end(), rng_);
    sense::RealizeContext ctx(world_, tolerances_, rng_());
    for (const sense::SenseCall& c : calls)
      if (std::bernoulli_distribution(0.5)(rng_)) c.sense->realize(ctx, c.bodies, true);
  }

  // Puts the objects where the arrangement says, supports before what they carry, hands last.
  // An object already resting on its support stays where the scene has it. An object in two
  // hands is carried between them, raised from where it stands, as lift_together leaves it.
  bool apply(const Arrangement& a, std::string& problem) {
    sense::RealizeContext ctx(world_, tolerances_, rng_());
    std::vector<BodyIndex> order;
    std::set<BodyIndex> done;
    std::function<void(BodyIndex)> visit = [&](BodyIndex x) {
      if (done.count(x)) return;
      done.insert(x);
      auto s = a.support.find(x);
      if (s != a.support.end() && world_.role(s->second) == model::BodyRole::Object) visit(s->second);
      order.push_back(x);
    };
    for (const auto& [x, s] : a.support) visit(x);
    for (BodyIndex x : order) {
      auto support = a.support.find(x);
      if (support == a.support.end()) continue;  // a support the arrangement does not move
      BodyIndex s = support->second;
      if (restingOn(x, s)) continue;
      if (world_.role(s) == model::BodyRole::Object) {
        if (!ctx.placeOn(x, s)) return fail(ctx, problem);
        continue;
      }
      // Well inside the reach annulus, where a top-down grasp and a placement above a stack
      // both have joint-limit-respecting solutions.
      auto in_reach = [&](const Eigen::Vector3d& c) {
        for (BodyIndex r : world_.bodies(model::BodyRole::Robot)) {
          Eigen::Vector3d base = world_.basePose(r).translation();
          double dist = std::hypot(base.x() - c.x(), base.y() - c.y());
          if (dist >= tolerances_.reach_min + 0.15 && dist <= tolerances_.reach_max - 0.18) return true;
        }
        return world_.bodies(model::BodyRole::Robot).empty();
      };
      std::optional<Eigen::Isometry3d> spot = ctx.findSpot(x, s, in_reach);
      if (!spot) spot = ctx.findSpot(x, s);
      if (!spot) {
        problem = "no free spot for " + world_.name(x) + " on " + world_.name(s);
        return false;
      }
      world_.setObjectPose(x, *spot);
    }
    for (const auto& [x, holders] : a.hands) {
      if (holders.size() == 1) {
        arm::placeInHandCarried(world_, holders.front(), x);
      } else if (!arm::setUpCarriedTogether(world_, holders, x, kCarriedTogetherLift, &problem)) {
        return false;
      }
    }
    return true;
  }

 private:
  bool restingOn(BodyIndex x, BodyIndex s) const {
    static const sense::SenseDefinition* resting = sense::standardSenses().find("resting_on");
    return resting && resting->test(world_, {x, s}, tolerances_);
  }
  bool fail(const sense::RealizeContext& ctx, std::string& problem) {
    problem = ctx.problems().empty() ? "the arrangement could not be set up" : ctx.problems().front();
    return false;
  }
  bool occupied(const Arrangement& a, BodyIndex s) const {
    for (const auto& [x, support] : a.support)
      if (support == s) return true;
    return false;
  }
  bool holds(const Arrangement& a, BodyIndex r) const {
    for (const auto& [x, holders] : a.hands)
      if (std::find(holders.begin(), holders.end(), r) != holders.end()) return true;
    return false;
  }
  bool cycles(const Arrangement& a, BodyIndex x, BodyIndex y) const {
    for (BodyIndex at = y, guard = 0; guard < 64; ++guard) {
      if (at == x) return true;
      auto it = a.support.find(at);
      if (it == a.support.end()) return false;
      at = it->second;
    }
    return true;
  }
  // Whether the support predicate's types allow x on s.
  bool fits(BodyIndex x, BodyIndex s) const {
    if (impl_.resting_on == model::kNone) return false;
    const model::Predicate& p = d_.predicates[impl_.resting_on];
    const model::Scene& scene = d_.scenes.at(set_.scene);
    return d_.isSubtype(scene.bodies.at(x).type, p.params[0].type.object_type) &&
           d_.isSubtype(scene.bodies.at(s).type, p.params[1].type.object_type);
  }

  const model::Domain& d_;
  const model::TaskSet& set_;
  sim::World& world_;
  const SimTrialRunner::Impl& impl_;
  std::mt19937_64& rng_;
  sense::SenseTolerances tolerances_;
};

// Every atom of every sensable predicate over objects with a scene body.
State senseAll(const model::Domain& d, const model::TaskSet& set, const sim::World& world,
               const sense::PredicateSensor& sensor, const std::vector<bool>& sensed) {
  std::vector<Atom> atoms;
  for (PredicateId p = 0; p < d.predicates.size(); ++p) {
    if (!sensed[p]) continue;
    for (Atom& a : ground::allAtoms(d, set, p)) {
      std::optional<bool> holds = sensor.holds(world, p, a.args);
      if (holds && *holds) atoms.push_back(std::move(a));
    }
  }
  return State(std::move(atoms));
}

}  // namespace

TrialResult SimTrialRunner::Impl::run(const TrialRequest& request) const {
  TrialResult result;
  const model::TaskSet& set = domain.task_sets.at(request.task_set);
  if (set.scene == model::kNone) {
    result.problems.push_back("task set " + domain.nameOf(set.name) + " has no scene to simulate");
    return result;
  }
  const model::Scene& scene = domain.scenes.at(set.scene);
  DiagnosticSink diags;
  std::unique_ptr<sim::World> world = sim::World::build(domain, scene, robots.at(set.scene), diags);
  if (!world) {
    result.problems.push_back("the scene cannot be simulated");
    return result;
  }
  sense::PredicateSensor sensor(domain, set);
  std::mt19937_64 rng(request.seed);

  // The literals to realize: the request, and with a closed start the absence of every other
  // atom of the closed predicates.
  std::vector<GroundLiteral> wanted;
  for (const GroundLiteral& l : request.start)
    if (l.predicate < sensed.size() && sensed[l.predicate]) wanted.push_back(l);
  if (!request.randomize_others) {
    State listed;
    for (const GroundLiteral& l : wanted)
      if (!l.negated) listed.insert(ground::toAtom(l));
    for (PredicateId p : request.closed) {
      if (p >= sensed.size() || !sensed[p]) continue;
      for (const Atom& a : ground::allAtoms(domain, set, p))
        if (!listed.holds(a)) wanted.push_back(ground::toLiteral(a, true));
    }
  }

  sim::WorldSnapshot fresh = world->snapshot();
  sense::RealizeResult realized;
  const int attempts = request.randomize_others ? options.set_up_attempts : 1;
  for (int attempt = 0; attempt <= attempts && !realized.ok; ++attempt) {
    world->restore(fresh);
    Arranger arranger(domain, set, *world, *this, rng);
    std::set<BodyIndex> keep_clear, keep_empty;
    Arrangement arrangement = arranger.fixed(wanted, keep_clear, keep_empty);
    // The last attempt leaves the open atoms to the realizers alone.
    if (request.randomize_others && attempt < attempts)
      arranger.randomize(arrangement, keep_clear, keep_empty);
    std::string problem;
    if (!arranger.apply(arrangement, problem)) {
      realized.ok = false;
      realized.problems = {problem};
      continue;
    }
    if (request.randomize_others && attempt < attempts) arranger.randomizeStates(sensor, wanted);
    sense::RealizeOptions ro;
    ro.seed = rng();
    ro.settle_time = options.settle_before;
    realized = sense::realizeState(*world, sensor, wanted, ro);
  }
  if (!realized.ok && !request.randomize_others) {
    // A closed start the set-up cannot reproduce exactly (reach of an object in the hand depends
    // on the arm's pose, which a state does not record; an object at the end of a trial stands
    // where no set-up puts it): reproduce the arrangement — what rests on what, what is in which
    // hand — and the declared predicates, but not the reach of movable objects (the physics
    // decides it where the set-up puts them); the sensed start says what held.
    auto movable = [&](ObjectIndex o) {
      return o < set.objects.size() && set.objects[o].scene_body != model::kNone &&
             world->role(set.objects[o].scene_body) == model::BodyRole::Object;
    };
    std::vector<GroundLiteral> arrangement;
    for (const GroundLiteral& l : wanted) {
      bool closed = std::find(request.closed.begin(), request.closed.end(), l.predicate) !=
                    request.closed.end();
      if (l.predicate == in_reach && std::any_of(l.args.begin(), l.args.end(), movable)) continue;
      if (closed || l.predicate == resting_on || l.predicate == grasped) arrangement.push_back(l);
    }
    world->restore(fresh);
    Arranger arranger(domain, set, *world, *this, rng);
    std::set<BodyIndex> keep_clear, keep_empty;
    Arrangement placed = arranger.fixed(arrangement, keep_clear, keep_empty);
    std::string problem;
    if (arranger.apply(placed, problem)) {
      sense::RealizeOptions ro;
      ro.seed = rng();
      ro.settle_time = options.settle_before;
      sense::RealizeResult relaxed = sense::realizeState(*world, sensor, arrangement, ro);
      if (relaxed.ok) realized = relaxed;
    }
  }
  if (!realized.ok) {
    result.problems = realized.problems;
    return result;
  }
  result.realized = true;
  result.start = senseAll(domain, set, *world, sensor, sensed);

  if (request.policy == model::kNone) {
    result.end = result.start;
    result.policy_succeeded = true;
    return result;
  }
  arm::PolicyBinding binding;
  for (ObjectIndex o : request.objects) {
    BodyIndex b = o < set.objects.size() ? set.objects[o].scene_body : model::kNone;
    if (b == model::kNone) {
      result.realized = false;
      result.problems.push_back("object " + domain.nameOf(set.objects.at(o).name) +
                                " has no body in the scene");
      return result;
    }
    binding.objects.push_back(b);
  }
  binding.hyperparameters = request.hyperparameters;
  const model::PolicyTemplate& policy = domain.policies.at(request.policy);
  arm::PolicyRunner runner(domain, scene, policy, binding);
  double t0 = world->time();
  std::map<Atom, double> first_false, first_true;
  auto watch = [&] {
    const State now = senseAll(domain, set, *world, sensor, sensed);
    const double t = world->time() - t0;
    for (const Atom& a : result.start.atoms())
      if (!now.holds(a)) first_false.emplace(a, t);
    for (const Atom& a : now.atoms())
      if (!result.start.holds(a)) first_true.emplace(a, t);
  };
  const arm::PolicyReport& report =
      runner.runToCompletion(*world, options.policy_timeout, options.watch_period, watch);
  result.first_false.assign(first_false.begin(), first_false.end());
  result.first_true.assign(first_true.begin(), first_true.end());
  result.policy_succeeded = report.status == arm::StepStatus::Success;
  result.failure_reason = report.reason;
  result.integrator_attempts = report.integrator_attempts;
  result.peak_integrator_rate = report.peak_integrator_rate;
  double error = 0;
  for (const arm::StepReport& s : report.steps)
    if (s.outcome.has_target) error = std::max(error, s.outcome.position_error);
  result.errors.push_back({"position_error_m", error});
  if (!result.policy_succeeded && report.failed_step && !policy.steps.empty()) {
    // How much of the policy was left when it failed: a door swung to 75° of an asked 110°
    // before the arm ran out of reach is nearer success than one that stopped at 30°, and
    // nearer still with a smaller angle asked. The steps before the failed one all finished.
    double completed = 0;
    for (const arm::StepReport& s : report.steps)
      if (s.index == *report.failed_step) completed = s.outcome.completed;
    const double done = static_cast<double>(*report.failed_step) + completed;
    result.errors.push_back(
        {"unfinished_fraction", 1 - done / static_cast<double>(policy.steps.size())});
  }
  // After a stall the bodies are still pressed into each other: settling would crawl on.
  if (!report.stalled) world->settle(options.settle_after);
  result.simulated_seconds = world->time() - t0;
  result.end = senseAll(domain, set, *world, sensor, sensed);
  return result;
}

SimTrialRunner::SimTrialRunner(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SimTrialRunner::~SimTrialRunner() = default;

std::unique_ptr<SimTrialRunner> SimTrialRunner::create(const model::Domain& domain,
                                                       const FileSystem& fs, SourceMap& sources,
                                                       DiagnosticSink& diagnostics,
                                                       SimTrialOptions options) {
  auto impl = std::unique_ptr<Impl>(new Impl{domain, options, {}, {}});
  for (const model::TaskSet& set : domain.task_sets) {
    if (set.scene == model::kNone || impl->robots.count(set.scene)) continue;
    impl->robots[set.scene] = sim::loadSceneRobots(domain.scenes[set.scene], fs, sources, diagnostics);
  }
  if (diagnostics.hasErrors()) return nullptr;
  const sense::SenseRegistry& registry = sense::standardSenses();
  impl->sensed.assign(domain.predicates.size(), false);
  for (PredicateId p = 0; p < domain.predicates.size(); ++p) {
    const std::string& sense = senseName(domain, p);
    impl->sensed[p] = !sense.empty() && registry.find(sense) != nullptr;
    if (sense == "resting_on" && impl->resting_on == model::kNone) impl->resting_on = p;
    if (sense == "grasped" && impl->grasped == model::kNone) impl->grasped = p;
    if (sense == "nothing_on" && impl->nothing_on == model::kNone) impl->nothing_on = p;
    if (sense == "gripper_empty" && impl->gripper_empty == model::kNone) impl->gripper_empty = p;
    if (sense == "in_reach" && impl->in_reach == model::kNone) impl->in_reach = p;
  }
  return std::unique_ptr<SimTrialRunner>(new SimTrialRunner(std::move(impl)));
}

TrialResult SimTrialRunner::run(const TrialRequest& request) {
  auto start = std::chrono::steady_clock::now();
  TrialResult r = impl_->run(request);
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

bool SimTrialRunner::senses(PredicateId p) const {
  return p < impl_->sensed.size() && impl_->sensed[p];
}

}  // namespace btgc::trial
